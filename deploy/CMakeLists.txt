remps_library(NAME remps_demo
  SRCS demo.cc
  HDRS demo.h
  DEPS remps_config remps_registry remps_rollout)

remps_library(NAME remps_run_command
  SRCS run_command.cc
  HDRS run_command.h
  DEPS remps_config remps_runner)

remps_library(NAME remps_aggregate
  SRCS aggregate.cc
  HDRS aggregate.h
  DEPS remps_cmdp)

remps_binary(NAME remps
  SRCS remps_main.cc
  DEPS remps_demo remps_run_command remps_aggregate)

remps_test(NAME deploy_test
  SRCS aggregate_test.cc run_command_test.cc
  DEPS remps_aggregate remps_run_command)
