remps_library(NAME remps_learner_core
  SRCS dual.cc sample_set.cc projection.cc stationary_projection.cc identifiability.cc remps_algorithm.cc finite_tools.cc exact_remps.cc
  HDRS dual.h sample_set.h projection.h identifiability.h finite_tools.h exact_remps.h algorithm.h remps_algorithm.h
  DEPS remps_math remps_cmdp remps_policy remps_model remps_rollout remps_idl_proto)

remps_test(NAME remps_core_test
  SRCS dual_test.cc projection_test.cc exact_remps_test.cc remps_algorithm_test.cc
  DEPS remps_learner_core)

remps_benchmark(NAME remps_benchmark
  SRCS remps_benchmark.cc
  DEPS remps_learner_core)
