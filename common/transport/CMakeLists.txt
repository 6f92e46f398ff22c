remps_library(NAME remps_transport
  SRCS messages.cc batch_validation.cc in_process_bus.cc run_watch.cc
  HDRS messages.h batch_validation.h bus.h in_process_bus.h run_watch.h
       undecodable_streak.h rejoining_session.h
  DEPS remps::cmdp remps::rollout)

remps_test(NAME transport_test
  SRCS batch_validation_test.cc in_process_bus_test.cc
  DEPS remps::transport)

add_subdirectory(dds)
