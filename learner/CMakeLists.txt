add_subdirectory(remps)
add_subdirectory(baselines)
add_subdirectory(runner)

remps_library(NAME remps_assignment_sizing
  SRCS assignment_sizing.cc
  HDRS assignment_sizing.h)

remps_test(NAME assignment_sizing_test
  SRCS assignment_sizing_test.cc
  DEPS remps_assignment_sizing)

# The distributed sampler and the learner process (the only learner code that sees DDS).
remps_library(NAME remps_dds_sampler
  SRCS dds_sampler.cc
  HDRS dds_sampler.h
  DEPS remps_runner remps_transport_dds remps_transport remps_assignment_sizing)

remps_binary(NAME remps-learner
  SRCS learner_main.cc
  DEPS remps_dds_sampler remps_runner remps_config)
