remps_library(NAME remps_rollout
  SRCS transition_batch.cc rollout.cc
  HDRS transition_batch.h rollout.h
  DEPS remps::cmdp remps::policy)

remps_test(NAME rollout_test
  SRCS rollout_test.cc
  DEPS remps::rollout)

remps_benchmark(NAME rollout_benchmark
  SRCS rollout_benchmark.cc
  DEPS remps::rollout)
