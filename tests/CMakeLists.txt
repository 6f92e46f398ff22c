# Multi-process and multi-namespace integration tests. Unit tests sit beside the code.
remps_test(NAME demo_integration_test
  SRCS demo_integration_test.cc
  DEPS remps_demo)

# A test that starts remps processes: it runs alone (SERIAL), finds the executables in
# build/bin and the DDS profiles in deploy/dds, and is rebuilt with them.
function(remps_process_test NAME)
  remps_test(NAME ${NAME} SERIAL SRCS ${NAME}.cc DEPS ${ARGN})
  if(TARGET ${NAME})
    target_compile_definitions(${NAME} PRIVATE
      REMPS_BIN_DIR="${PROJECT_BINARY_DIR}/bin"
      REMPS_DDS_PROFILES="${PROJECT_SOURCE_DIR}/deploy/dds/profiles.xml")
    add_dependencies(${NAME} remps remps-learner remps-actor remps-configurator)
  endif()
endfunction()

remps_process_test(distributed_test)
remps_process_test(actor_fault_test)
remps_process_test(bad_input_test remps_transport_dds)
remps_process_test(learner_fault_test)
remps_process_test(configurator_fault_test)
remps_process_test(operations_test)
remps_process_test(multi_machine_test)
remps_process_test(learned_model_test)
remps_process_test(scr_process_test remps_scr)

# The roles over an in-process bus, stepped from one thread: no processes.
remps_test(NAME roles_test
  SRCS roles_test.cc
  DEPS remps_actor_core remps_configurator_core remps_sampling remps_registry
       remps_config)
