remps_library(NAME remps_math
  SRCS log_sum_exp.cc mlp.cc
  HDRS log_sum_exp.h mlp.h
  DEPS remps_base Eigen3::Eigen)

remps_test(NAME math_test
  SRCS log_sum_exp_test.cc mlp_test.cc
  DEPS remps_math)
