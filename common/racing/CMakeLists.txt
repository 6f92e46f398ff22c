remps_library(NAME remps_racing
  SRCS track.cc vehicle.cc
  HDRS track.h vehicle.h
  DEPS remps_base)
target_compile_definitions(remps_racing PRIVATE
  REMPS_TRACKS_DIR="${PROJECT_SOURCE_DIR}/deploy/tracks")

remps_test(NAME racing_test
  SRCS track_test.cc vehicle_test.cc
  DEPS remps_racing)
