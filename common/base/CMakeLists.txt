find_package(Boost 1.74 REQUIRED)
find_package(ZLIB REQUIRED)

remps_library(NAME remps_base
  SRCS status.cc clock.cc data_dir.cc checksummed_file.cc check.cc logging.cc process.cc file_io.cc number_list.cc
       run_dir_lock.cc memory_limit.cc closest_name.cc
  HDRS status.h clock.h data_dir.h checksummed_file.h check.h logging.h random.h parallel.h process.h file_io.h
       number_list.h run_dir_lock.h memory_limit.h closest_name.h status_matchers.h
  DEPS spdlog::spdlog Boost::headers OpenMP::OpenMP_CXX
  PRIVATE_DEPS ZLIB::ZLIB)

remps_test(NAME base_test
  SRCS status_test.cc random_test.cc check_test.cc file_io_test.cc
       number_list_test.cc run_dir_lock_test.cc memory_limit_test.cc
  DEPS remps::base)

# The start-up check of the CPU against the build's instruction set, for every
# executable (remps_binary) and the Python module: an object of its own, for
# the x86-64 baseline whatever the build's level.
add_library(remps_cpu_level_guard OBJECT cpu_level_guard.cc)
target_compile_options(remps_cpu_level_guard PRIVATE -march=x86-64 ${REMPS_WARNINGS})
target_compile_definitions(remps_cpu_level_guard PRIVATE
  REMPS_REQUIRED_CPU_FEATURES="${REMPS_REQUIRED_CPU_FEATURES}"
  REMPS_BUILD_ARCH="${REMPS_BUILD_ARCH_NAME}")
set_target_properties(remps_cpu_level_guard PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The build's provenance (build_info.h): the commit is read at every build.
set(build_commit_dir ${CMAKE_CURRENT_BINARY_DIR}/gen)
add_custom_target(remps_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT=${build_commit_dir}/build_commit.h
          -P ${PROJECT_SOURCE_DIR}/cmake/WriteBuildCommit.cmake
  BYPRODUCTS ${build_commit_dir}/build_commit.h
  COMMENT "the sources' commit")
remps_library(NAME remps_base_build_info
  SRCS build_info.cc
  HDRS build_info.h)
add_dependencies(remps_base_build_info remps_build_commit)
target_include_directories(remps_base_build_info PRIVATE ${build_commit_dir})
target_compile_definitions(remps_base_build_info PRIVATE
  REMPS_VERSION="${PROJECT_VERSION}"
  REMPS_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
  REMPS_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  REMPS_BUILD_ARCH="${REMPS_BUILD_ARCH_NAME}")
