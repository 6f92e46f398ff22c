remps_library(NAME remps_record
  SRCS transition_record.cc
  HDRS transition_record.h
  DEPS remps_rollout remps_idl_proto)

remps_test(NAME record_test
  SRCS transition_record_test.cc
  DEPS remps_record)
