remps_library(NAME remps_learner_core
  SRCS dual.cc
  HDRS dual.h
  DEPS remps_math)

remps_test(NAME remps_core_test
  SRCS dual_test.cc
  DEPS remps_learner_core)
