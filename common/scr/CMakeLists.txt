remps_library(NAME remps_scr
  SRCS scr_protocol.cc udp_socket.cc scr_environment.cc scr_server.cc
  HDRS scr_protocol.h udp_socket.h scr_environment.h scr_server.h
  DEPS remps::racing remps::base)

remps_test(NAME scr_test
  SRCS scr_protocol_test.cc scr_bridge_test.cc
  DEPS remps::scr remps::policy remps::rollout)

remps_benchmark(NAME scr_benchmark
  SRCS scr_benchmark.cc
  DEPS remps::scr)
