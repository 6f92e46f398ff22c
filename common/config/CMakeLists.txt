remps_library(NAME remps_config
  SRCS experiment_config.cc overrides.cc
  HDRS experiment_config.h overrides.h
  DEPS remps::base remps::idl::proto remps::environment::registry
       remps::environments)

remps_test(NAME config_test
  SRCS experiment_config_test.cc overrides_test.cc
  DEPS remps::config)
