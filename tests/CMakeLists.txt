# Multi-process and multi-namespace integration tests. Unit tests sit beside the code.
remps_test(NAME demo_integration_test
  SRCS demo_integration_test.cc
  DEPS remps_demo)
