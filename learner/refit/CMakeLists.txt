remps_library(NAME remps_learner_refit
  SRCS model_in_force.cc transition_window.cc online_refit.cc
  HDRS model_in_force.h transition_window.h online_refit.h
  DEPS remps::model remps::record remps::rollout remps::idl::proto)

remps_test(NAME refit_test
  SRCS online_refit_test.cc
  DEPS remps::learner::refit remps::config)

remps_benchmark(NAME refit_benchmark
  SRCS refit_benchmark.cc
  DEPS remps::learner::refit remps::policy)
