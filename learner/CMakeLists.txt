add_subdirectory(algorithm)
add_subdirectory(remps)
add_subdirectory(baselines)
add_subdirectory(sampling)
add_subdirectory(refit)
add_subdirectory(runner)

remps_binary(NAME remps-learner
  SRCS learner_main.cc
  DEPS remps::learner::runner remps::learner::sampling remps::config remps::cli remps::transport::dds)
