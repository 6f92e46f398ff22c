# Multi-process and multi-namespace integration tests. Unit tests sit beside the code.
remps_test(NAME demo_integration_test
  SRCS demo_integration_test.cc
  DEPS remps_demo)

remps_test(NAME distributed_test SERIAL
  SRCS distributed_test.cc
  DEPS)
if(TARGET distributed_test)
  target_compile_definitions(distributed_test PRIVATE REMPS_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
  add_dependencies(distributed_test remps remps-learner remps-actor remps-configurator)
endif()

remps_test(NAME actor_fault_test SERIAL
  SRCS actor_fault_test.cc
  DEPS)
if(TARGET actor_fault_test)
  target_compile_definitions(actor_fault_test PRIVATE REMPS_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
  add_dependencies(actor_fault_test remps remps-learner remps-actor remps-configurator)
endif()

remps_test(NAME bad_input_test SERIAL
  SRCS bad_input_test.cc
  DEPS remps_transport_dds)
if(TARGET bad_input_test)
  target_compile_definitions(bad_input_test PRIVATE REMPS_BIN_DIR="${PROJECT_BINARY_DIR}/bin"
    REMPS_DDS_PROFILES="${PROJECT_SOURCE_DIR}/deploy/dds/profiles.xml")
  add_dependencies(bad_input_test remps remps-learner remps-actor remps-configurator)
endif()

remps_test(NAME learner_fault_test SERIAL
  SRCS learner_fault_test.cc
  DEPS)
if(TARGET learner_fault_test)
  target_compile_definitions(learner_fault_test PRIVATE REMPS_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
  add_dependencies(learner_fault_test remps remps-learner remps-actor remps-configurator)
endif()

remps_test(NAME configurator_fault_test SERIAL
  SRCS configurator_fault_test.cc
  DEPS)
if(TARGET configurator_fault_test)
  target_compile_definitions(configurator_fault_test PRIVATE
    REMPS_BIN_DIR="${PROJECT_BINARY_DIR}/bin"
    REMPS_DDS_PROFILES="${PROJECT_SOURCE_DIR}/deploy/dds/profiles.xml")
  add_dependencies(configurator_fault_test remps remps-learner remps-actor remps-configurator)
endif()
