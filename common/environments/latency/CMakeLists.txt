# A step that waits (latency_cmdp.h): the environment of the scale runs and
# benchmarks, where hundreds of actor processes share two cores.
remps_environment(NAME latency
  SRCS latency_cmdp.cc latency_registration.cc
  HDRS latency_cmdp.h
  DEPS remps::cmdp remps::model)

remps_test(NAME latency_test
  SRCS latency_cmdp_test.cc
  DEPS remps::environments remps::registry remps::rollout remps::policy)

remps_benchmark(NAME latency_benchmark
  SRCS latency_benchmark.cc
  DEPS remps_environment_latency)
