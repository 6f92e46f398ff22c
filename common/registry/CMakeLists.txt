remps_library(NAME remps_registry
  SRCS registry.cc
  HDRS registry.h
  DEPS remps::environment::registry remps::environments remps::policy
       remps::idl::proto)

remps_test(NAME registry_test
  SRCS registry_test.cc
  DEPS remps::registry remps::config)
