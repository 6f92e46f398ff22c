remps_library(NAME remps_policy
  SRCS policy.cc chain_policy.cc linear_softmax_policy.cc gaussian_policy.cc
  HDRS policy.h chain_policy.h linear_softmax_policy.h gaussian_policy.h
  DEPS remps::cmdp remps::math)

remps_test(NAME policy_test
  SRCS policy_test.cc
  DEPS remps::policy)
