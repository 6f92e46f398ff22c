remps_library(NAME remps_record
  SRCS transition_record.cc recorded_dataset.cc
  HDRS transition_record.h recorded_dataset.h
  DEPS remps::rollout remps::model remps::idl::proto)

remps_test(NAME record_test
  SRCS transition_record_test.cc
  DEPS remps::record)
