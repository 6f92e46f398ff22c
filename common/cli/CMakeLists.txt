find_package(CLI11 REQUIRED)

# Command-line parsing shared by every executable (CLI11), and RUN_DIR/bus.txt:
# where a run's processes meet.
remps_library(NAME remps_cli
  SRCS command_line.cc bus_file.cc
  HDRS command_line.h bus_file.h
  DEPS remps::base CLI11::CLI11)
# The version names the instruction set the build needs (cmake/RempsArch.cmake).
target_compile_definitions(remps_cli PRIVATE
  REMPS_VERSION="${PROJECT_VERSION}" REMPS_BUILD_ARCH="${REMPS_BUILD_ARCH_NAME}")

remps_test(NAME cli_test
  SRCS command_line_test.cc bus_file_test.cc
  DEPS remps::cli)
