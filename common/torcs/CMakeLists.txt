# Laps of Debian's TORCS for setups of the racing task (torcs_evaluator.h).
remps_library(NAME remps_torcs
  SRCS torcs_params.cc torcs_files.cc torcs_evaluator.cc
  HDRS torcs_params.h torcs_files.h torcs_evaluator.h
  DEPS remps::base tinyxml2::tinyxml2)

# Against the installed TORCS (deploy/install_deps.sh installs it).
remps_test(NAME torcs_test
  SRCS torcs_files_test.cc torcs_evaluator_test.cc
  DEPS remps::torcs)
if(TARGET torcs_test)
  target_compile_definitions(torcs_test PRIVATE
    REMPS_TORCS_TESTDATA="${CMAKE_CURRENT_SOURCE_DIR}/testdata")
endif()

remps_benchmark(NAME torcs_benchmark
  SRCS torcs_benchmark.cc
  DEPS remps::torcs)
