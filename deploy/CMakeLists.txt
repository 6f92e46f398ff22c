remps_library(NAME remps_demo
  SRCS demo.cc
  HDRS demo.h
  DEPS remps_config remps_registry remps_rollout)

remps_binary(NAME remps
  SRCS remps_main.cc
  DEPS remps_demo)
