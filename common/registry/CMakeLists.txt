remps_library(NAME remps_registry
  SRCS registry.cc
  HDRS registry.h
  DEPS remps_cmdp remps_model remps_policy remps_idl_proto)
