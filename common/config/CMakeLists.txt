remps_library(NAME remps_config
  SRCS experiment_config.cc
  HDRS experiment_config.h
  DEPS remps_base remps_idl_proto)

remps_test(NAME config_test
  SRCS experiment_config_test.cc
  DEPS remps_config)
