cmake_minimum_required(VERSION 3.25)
project(remps VERSION 0.1.0 LANGUAGES CXX)

# C++23 for std::expected: errors are values at every module boundary.
set(CMAKE_CXX_STANDARD 23)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(REMPS_WERROR "Treat warnings as errors (on in CI)" OFF)
option(REMPS_BUILD_TESTS "Build the GoogleTest suites" ON)
option(REMPS_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

# Designated initialisers rely on default member values, so omitted fields are intended.
# g++ 12 reports false -Wrestrict errors inside std::string concatenation (GCC PR 105329).
set(REMPS_WARNINGS -Wall -Wextra -Wno-missing-field-initializers -Wno-restrict)
if(REMPS_WERROR)
  list(APPEND REMPS_WARNINGS -Werror)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(RempsHelpers)
include(RempsArch)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Parallelism is explicit (common/base/parallel.h: a fixed split of the samples,
# reduced in a fixed order). Eigen would otherwise spread a large matrix product
# over OpenMP's threads on its own, inside a projection that was given one.
add_compile_definitions(EIGEN_DONT_PARALLELIZE)
find_package(NLopt REQUIRED)
find_package(Protobuf REQUIRED)
find_package(spdlog REQUIRED)
# TORCS's XML files (common/torcs).
find_package(tinyxml2 REQUIRED CONFIG)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)
# The Python API (deploy/python) and environments written in Python
# (common/python_host) are for Debian's Python, whatever `python3` PATH finds.
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH
    "the Python the remps module is built for and environments run in")
find_package(Python 3.11 REQUIRED COMPONENTS Interpreter Development)
find_package(pybind11 2.10 REQUIRED CONFIG)
# The static libraries are linked into the Python module as well as into the
# executables, so every object is position-independent; without semantic
# interposition the compiler still inlines and calls directly as for -fPIE.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)
# OpenMP (libgomp, part of g++) runs ParallelFor on a persistent thread team.
find_package(OpenMP REQUIRED)

if(REMPS_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
endif()
if(REMPS_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# The build tree has an installation's layout: executables in bin/, shipped data
# in share/remps/ (linked to the sources, so edits need no rebuild).
set(REMPS_DATA_DIRS tracks dds configs security prometheus slurm)
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/remps)
foreach(dir ${REMPS_DATA_DIRS})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/deploy/${dir}
       ${PROJECT_BINARY_DIR}/share/remps/${dir} SYMBOLIC)
endforeach()

# An installation has the same layout (GNUInstallDirs: bin/, share/remps/), so
# every executable finds its data relative to where it is installed.
include(GNUInstallDirs)
foreach(dir ${REMPS_DATA_DIRS})
  install(DIRECTORY deploy/${dir} DESTINATION ${CMAKE_INSTALL_DATADIR}/remps
          USE_SOURCE_PERMISSIONS)
endforeach()
include(cmake/Packaging.cmake)

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(actor)
add_subdirectory(learner)
add_subdirectory(configurator)
add_subdirectory(deploy)
add_subdirectory(tests)
