remps_library(NAME remps_racing
  SRCS track.cc torcs_track.cc vehicle.cc racing_cmdp.cc racing_line.cc
       driver.cc
  HDRS track.h torcs_track.h vehicle.h racing_cmdp.h racing_line.h driver.h
  DEPS remps::cmdp
  PRIVATE_DEPS remps::torcs)

remps_test(NAME racing_test
  SRCS track_test.cc torcs_track_test.cc vehicle_test.cc racing_cmdp_test.cc
       racing_line_test.cc driver_test.cc
  DEPS remps::racing)

remps_benchmark(NAME racing_benchmark
  SRCS racing_benchmark.cc
  DEPS remps::racing)
