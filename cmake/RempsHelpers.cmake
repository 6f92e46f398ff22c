# One helper per kind of target, so that every folder's CMakeLists.txt reads like a
# manifest: NAME, SRCS, HDRS, DEPS. A folder is one library (and at most the
# executable it serves); its target is named after the folder's path below common/
# (remps_transport_dds for common/transport/dds, remps_learner_remps for
# learner/remps), and other folders link it by its alias, remps::transport::dds.

include_guard(GLOBAL)

# remps_library(NAME name [SRCS ...] [HDRS ...] [DEPS ...] [PRIVATE_DEPS ...])
# DEPS are what the headers need (PUBLIC); PRIVATE_DEPS only what the sources
# need. A header-only library is declared by giving no SRCS.
function(remps_library)
  cmake_parse_arguments(ARG "" "NAME" "SRCS;HDRS;DEPS;PRIVATE_DEPS" ${ARGN})
  if(ARG_SRCS)
    add_library(${ARG_NAME} STATIC ${ARG_SRCS} ${ARG_HDRS})
    target_include_directories(${ARG_NAME} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(${ARG_NAME} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
    target_compile_options(${ARG_NAME} PRIVATE ${REMPS_WARNINGS})
  else()
    add_library(${ARG_NAME} INTERFACE ${ARG_HDRS})
    target_include_directories(${ARG_NAME} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${ARG_NAME} INTERFACE ${ARG_DEPS})
  endif()
  string(REGEX REPLACE "^remps_" "" alias ${ARG_NAME})
  string(REPLACE "_" "::" alias ${alias})
  add_library(remps::${alias} ALIAS ${ARG_NAME})
endfunction()

# remps_test(NAME name SRCS ... [DEPS ...] [SERIAL])
# A GoogleTest executable whose cases are registered with ctest one by one. SERIAL:
# the cases start processes of their own and run alone, so that the 2-core machine's
# other tests do not starve them.
function(remps_test)
  cmake_parse_arguments(ARG "SERIAL" "NAME" "SRCS;DEPS" ${ARGN})
  if(NOT REMPS_BUILD_TESTS)
    return()
  endif()
  add_executable(${ARG_NAME} ${ARG_SRCS})
  target_include_directories(${ARG_NAME} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_DEPS} GTest::gmock GTest::gtest_main)
  target_compile_options(${ARG_NAME} PRIVATE ${REMPS_WARNINGS})
  set_target_properties(${ARG_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                               ${PROJECT_BINARY_DIR}/tests)
  if(ARG_SERIAL)
    gtest_discover_tests(${ARG_NAME} DISCOVERY_TIMEOUT 60
                         PROPERTIES TIMEOUT 240 RUN_SERIAL TRUE)
  else()
    gtest_discover_tests(${ARG_NAME} DISCOVERY_TIMEOUT 60
                         PROPERTIES TIMEOUT 240)
  endif()
endfunction()

# remps_binary(NAME name SRCS ... [DEPS ...])
# An executable installed into build/bin. Each one hosts environments written
# in Python (common/python_host, linked whole so that it installs itself) and
# refuses a CPU older than the build's level (common/base/cpu_level_guard.cc).
function(remps_binary)
  cmake_parse_arguments(ARG "" "NAME" "SRCS;DEPS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SRCS} $<TARGET_OBJECTS:remps_cpu_level_guard>)
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_DEPS}
                        "$<LINK_LIBRARY:WHOLE_ARCHIVE,remps_python_host>"
                        "$<LINK_LIBRARY:WHOLE_ARCHIVE,remps_python_host_embedded>")
  target_compile_options(${ARG_NAME} PRIVATE ${REMPS_WARNINGS})
  set_target_properties(${ARG_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                               ${PROJECT_BINARY_DIR}/bin)
  install(TARGETS ${ARG_NAME} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

# remps_benchmark(NAME name SRCS ... [DEPS ...])
# A Google Benchmark executable in build/bench; never run by ctest.
function(remps_benchmark)
  cmake_parse_arguments(ARG "" "NAME" "SRCS;DEPS" ${ARGN})
  if(NOT REMPS_BUILD_BENCHMARKS)
    return()
  endif()
  add_executable(${ARG_NAME} ${ARG_SRCS})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_DEPS} benchmark::benchmark_main)
  target_compile_options(${ARG_NAME} PRIVATE ${REMPS_WARNINGS})
  set_target_properties(${ARG_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                               ${PROJECT_BINARY_DIR}/bench)
endfunction()

# remps_process_test(NAME name SRCS ... [DEPS ...])
# A test that starts remps processes: it runs alone (SERIAL), finds the executables in
# build/bin and the DDS profiles in deploy/dds, and is rebuilt with them.
function(remps_process_test)
  cmake_parse_arguments(ARG "" "NAME" "SRCS;DEPS" ${ARGN})
  remps_test(NAME ${ARG_NAME} SERIAL SRCS ${ARG_SRCS} DEPS remps::base ${ARG_DEPS})
  if(TARGET ${ARG_NAME})
    target_compile_definitions(${ARG_NAME} PRIVATE
      REMPS_BIN_DIR="${PROJECT_BINARY_DIR}/bin"
      REMPS_DDS_PROFILES="${PROJECT_SOURCE_DIR}/deploy/dds/profiles.xml"
      REMPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_dependencies(${ARG_NAME} remps remps-learner remps-actor remps-configurator)
  endif()
endfunction()

# remps_environment(NAME name SRCS ... [HDRS ...] [DEPS ...] [PRIVATE_DEPS ...])
# A registered environment (common/environments/<name>/): the library
# remps_environment_<name>, whose sources register it with
# REMPS_REGISTER_ENVIRONMENT (common/environment_registry). Every program that
# links remps::environments gets the whole library, so its registration runs
# although nothing names its symbols.
function(remps_environment)
  cmake_parse_arguments(ARG "" "NAME" "SRCS;HDRS;DEPS;PRIVATE_DEPS" ${ARGN})
  set(target remps_environment_${ARG_NAME})
  add_library(${target} STATIC ${ARG_SRCS} ${ARG_HDRS})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PUBLIC remps::environment::registry ${ARG_DEPS}
                        PRIVATE ${ARG_PRIVATE_DEPS})
  target_compile_options(${target} PRIVATE ${REMPS_WARNINGS})
  set_property(GLOBAL APPEND PROPERTY REMPS_ENVIRONMENT_TARGETS ${target})
endfunction()
