add_subdirectory(remps)
add_subdirectory(baselines)
add_subdirectory(runner)

# The distributed sampler's transport-free bookkeeping.
remps_library(NAME remps_collection_book
  SRCS assignment_sizing.cc episode_ledger.cc
  HDRS assignment_sizing.h episode_ledger.h)

remps_test(NAME collection_book_test
  SRCS assignment_sizing_test.cc episode_ledger_test.cc
  DEPS remps_collection_book)

# The distributed sampler and the learner process (the only learner code that sees DDS).
remps_library(NAME remps_dds_sampler
  SRCS dds_sampler.cc
  HDRS dds_sampler.h
  DEPS remps_runner remps_transport_dds remps_transport remps_collection_book)

remps_binary(NAME remps-learner
  SRCS learner_main.cc
  DEPS remps_dds_sampler remps_runner remps_config)
