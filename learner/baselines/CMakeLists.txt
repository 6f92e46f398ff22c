remps_library(NAME remps_learner_baselines
  SRCS gpomdp.cc spmi.cc
  HDRS gpomdp.h spmi.h
  DEPS remps::learner::algorithm remps::math remps::model)

remps_test(NAME baselines_test
  SRCS gpomdp_test.cc spmi_test.cc
  DEPS remps::learner::baselines remps::rollout)
