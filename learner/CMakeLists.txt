add_subdirectory(remps)
add_subdirectory(baselines)
add_subdirectory(sampling)
add_subdirectory(runner)

remps_binary(NAME remps-learner
  SRCS learner_main.cc
  DEPS remps_runner remps_sampling remps_config remps_cli remps_transport_dds)
