remps_library(NAME remps_record
  SRCS transition_record.cc
  HDRS transition_record.h
  DEPS remps::rollout remps::idl::proto)

remps_test(NAME record_test
  SRCS transition_record_test.cc
  DEPS remps::record)
