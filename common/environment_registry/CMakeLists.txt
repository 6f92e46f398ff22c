# The registry every environment registers with (environment_registry.h).
remps_library(NAME remps_environment_registry
  SRCS environment_registry.cc
  HDRS environment_registry.h
  DEPS remps::cmdp remps::model remps::base remps::idl::proto)
