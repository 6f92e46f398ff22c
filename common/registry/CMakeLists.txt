remps_library(NAME remps_registry
  SRCS registry.cc
  HDRS registry.h
  DEPS remps_cmdp remps_model remps_policy remps_racing remps_scr remps_idl_proto)

remps_test(NAME registry_test
  SRCS registry_test.cc
  DEPS remps_registry remps_config)
