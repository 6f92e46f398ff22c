remps_library(NAME remps_baselines
  SRCS gpomdp.cc spmi.cc
  HDRS gpomdp.h spmi.h
  DEPS remps_learner_core)

remps_test(NAME baselines_test
  SRCS gpomdp_test.cc spmi_test.cc
  DEPS remps_baselines)
