remps_library(NAME remps_learner_remps
  SRCS dual.cc sample_set.cc batched_terms.cc projection.cc stationary_projection.cc identifiability.cc remps_algorithm.cc adaptive_epsilon.cc projected_reward.cc exact_remps.cc
  HDRS dual.h sample_set.h batched_terms.h projection.h identifiability.h exact_remps.h remps_algorithm.h adaptive_epsilon.h projected_reward.h
  DEPS remps::learner::algorithm remps::math remps::cmdp remps::policy remps::model remps::rollout remps::idl::proto)

remps_test(NAME remps_core_test
  SRCS dual_test.cc projection_test.cc batched_projection_test.cc exact_remps_test.cc remps_algorithm_test.cc adaptive_epsilon_test.cc projected_reward_test.cc
  DEPS remps::learner::remps remps::racing)

remps_benchmark(NAME remps_benchmark
  SRCS remps_benchmark.cc iteration_benchmark.h
  DEPS remps::learner::remps)

remps_benchmark(NAME learned_remps_benchmark
  SRCS learned_remps_benchmark.cc iteration_benchmark.h
  DEPS remps::learner::remps remps::racing remps::record)
