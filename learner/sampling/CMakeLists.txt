# How the learner obtains an iteration's sample set: the Sampler interface, the
# in-process sampler, and the distributed sampler over the bus with its
# episode ledger and assignment sizing.
remps_library(NAME remps_learner_sampling
  SRCS in_process_sampler.cc distributed_sampler.cc episode_ledger.cc
       assignment_sizing.cc step_watchdog.cc
  HDRS sampler.h in_process_sampler.h distributed_sampler.h episode_ledger.h
       assignment_sizing.h step_watchdog.h
  DEPS remps::rollout remps::cmdp remps::policy remps::transport remps::base)

remps_test(NAME sampling_test
  SRCS in_process_sampler_test.cc episode_ledger_test.cc
       assignment_sizing_test.cc step_watchdog_test.cc distributed_sampler_test.cc
  DEPS remps::learner::sampling remps::registry remps::config)
