find_package(Boost 1.74 REQUIRED)
find_package(ZLIB REQUIRED)

remps_library(NAME remps_base
  SRCS status.cc clock.cc data_dir.cc checksummed_file.cc check.cc logging.cc process.cc file_io.cc number_list.cc
       run_dir_lock.cc memory_limit.cc
  HDRS status.h clock.h data_dir.h checksummed_file.h check.h logging.h random.h parallel.h process.h file_io.h
       number_list.h run_dir_lock.h memory_limit.h status_matchers.h
  DEPS spdlog::spdlog Boost::headers OpenMP::OpenMP_CXX
  PRIVATE_DEPS ZLIB::ZLIB)

remps_test(NAME base_test
  SRCS status_test.cc random_test.cc check_test.cc file_io_test.cc
       number_list_test.cc run_dir_lock_test.cc memory_limit_test.cc
  DEPS remps::base)
