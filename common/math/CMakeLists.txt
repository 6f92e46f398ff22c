remps_library(NAME remps_math
  SRCS log_sum_exp.cc mlp.cc bounded_minimizer.cc adam.cc
  HDRS log_sum_exp.h mlp.h bounded_minimizer.h adam.h sample_columns.h
  DEPS remps::base Eigen3::Eigen
  PRIVATE_DEPS NLopt::nlopt)

remps_test(NAME math_test
  SRCS log_sum_exp_test.cc mlp_test.cc bounded_minimizer_test.cc adam_test.cc
  DEPS remps::math)
