remps_library(NAME remps_baselines
  SRCS gpomdp.cc
  HDRS gpomdp.h
  DEPS remps_learner_core)

remps_test(NAME baselines_test
  SRCS gpomdp_test.cc
  DEPS remps_baselines)
