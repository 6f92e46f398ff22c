remps_library(NAME remps_transport
  SRCS batch_validation.cc
  HDRS messages.h batch_validation.h
  DEPS remps_cmdp remps_rollout)

remps_test(NAME transport_test
  SRCS batch_validation_test.cc
  DEPS remps_transport)

add_subdirectory(dds)
