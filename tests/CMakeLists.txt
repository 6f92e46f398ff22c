# Multi-process and multi-namespace integration tests. Unit tests sit beside the code.
remps_test(NAME demo_integration_test
  SRCS demo_integration_test.cc
  DEPS remps::deploy::cli)

remps_process_test(NAME distributed_test SRCS distributed_test.cc)
remps_process_test(NAME actor_fault_test SRCS actor_fault_test.cc
  DEPS remps::transport::dds)
remps_process_test(NAME learner_fault_test SRCS learner_fault_test.cc)
remps_process_test(NAME configurator_fault_test SRCS configurator_fault_test.cc)
remps_process_test(NAME operations_test SRCS operations_test.cc)
remps_process_test(NAME multi_machine_test SRCS multi_machine_test.cc)
remps_process_test(NAME learned_model_test SRCS learned_model_test.cc)
remps_process_test(NAME queue_example_test SRCS queue_example_test.cc)
remps_process_test(NAME torcs_sweep_test SRCS torcs_sweep_test.cc)
remps_process_test(NAME lifetime_test SRCS lifetime_test.cc)
remps_process_test(NAME prometheus_test SRCS prometheus_test.cc)
remps_process_test(NAME scr_process_test SRCS scr_process_test.cc DEPS remps::scr)

# The roles over an in-process bus, stepped from one thread: no processes.
remps_test(NAME roles_test
  SRCS roles_test.cc
  DEPS remps::actor remps::configurator remps::learner::sampling remps::registry
       remps::config)
