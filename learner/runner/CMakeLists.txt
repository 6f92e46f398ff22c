remps_library(NAME remps_learner_runner
  SRCS metrics_writer.cc transport_stats_writer.cc algorithm_factory.cc runner.cc checkpoint_io.cc
       memory_estimate.cc summary_text.cc
  HDRS metrics_writer.h transport_stats_writer.h algorithm_factory.h runner.h checkpoint_io.h
       memory_estimate.h summary_text.h
  DEPS remps::learner::sampling remps::learner::baselines remps::learner::remps remps::learner::refit remps::registry remps::config
       remps::base::build::info)

remps_test(NAME runner_test
  SRCS runner_test.cc file_damage_test.cc
  DEPS remps::learner::runner remps::record remps::model)
