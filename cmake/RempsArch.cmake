# The instruction set the build targets (REMPS_ARCH, a -march value).
#
# "host", the default, picks the highest of x86-64-v4 (AVX-512), x86-64-v3 (AVX2
# and FMA) and the x86-64 baseline that the building machine runs. The
# projections' batched arithmetic is bound by exp and log, which Eigen
# vectorises 3.3× faster with AVX2 and FMA than with the baseline's SSE2, and
# twice as fast again with AVX-512 (docs/performance.md). A build for other
# machines (a package) names the oldest one it must run on:
#   cmake -DREMPS_ARCH=x86-64 …     every x86-64 CPU
#   cmake -DREMPS_ARCH=x86-64-v3 …  Haswell (2013), Zen (2017) and later
# Results differ between instruction sets in the last bits (FMA rounds once),
# not otherwise.

include_guard(GLOBAL)
include(CheckCXXSourceRuns)

set(REMPS_ARCH "host" CACHE STRING
    "-march for the build: host (the build machine's x86-64 level), or a -march value")

# Runs a program built for -march=${level} that checks the CPU for ${features}
# (a list of __builtin_cpu_supports names); sets ${result}.
function(remps_host_runs level features result)
  set(checks "")
  foreach(feature ${features})
    string(APPEND checks " && __builtin_cpu_supports(\"${feature}\")")
  endforeach()
  set(CMAKE_REQUIRED_FLAGS "-march=${level}")
  check_cxx_source_runs("
    int main() {
      __builtin_cpu_init();
      return (1 ${checks}) ? 0 : 1;
    }" ${result})
  set(${result} ${${result}} PARENT_SCOPE)
endfunction()

if(REMPS_ARCH STREQUAL "host")
  remps_host_runs(x86-64-v4 "avx512f;avx512bw;avx512cd;avx512dq;avx512vl"
                  REMPS_HOST_HAS_X86_64_V4)
  remps_host_runs(x86-64-v3 "avx2;fma;bmi2" REMPS_HOST_HAS_X86_64_V3)
  if(REMPS_HOST_HAS_X86_64_V4)
    set(REMPS_RESOLVED_ARCH x86-64-v4)
  elseif(REMPS_HOST_HAS_X86_64_V3)
    set(REMPS_RESOLVED_ARCH x86-64-v3)
  else()
    set(REMPS_RESOLVED_ARCH "")
  endif()
else()
  set(REMPS_RESOLVED_ARCH ${REMPS_ARCH})
endif()

if(REMPS_RESOLVED_ARCH)
  add_compile_options(-march=${REMPS_RESOLVED_ARCH})
  message(STATUS "remps: building for -march=${REMPS_RESOLVED_ARCH}")
else()
  message(STATUS "remps: building for the compiler's default instruction set")
endif()

# The extensions the level implies, in __builtin_cpu_supports' names, from the
# compiler's own macros: what common/base/cpu_level_guard.cc checks at start.
set(remps_march_flag "")
if(REMPS_RESOLVED_ARCH)
  set(remps_march_flag -march=${REMPS_RESOLVED_ARCH})
endif()
execute_process(
  COMMAND ${CMAKE_CXX_COMPILER} ${remps_march_flag} -dM -E -x c++ /dev/null
  OUTPUT_VARIABLE remps_arch_macros ERROR_QUIET)
set(REMPS_REQUIRED_CPU_FEATURES "")
foreach(pair SSE3:sse3 SSSE3:ssse3 SSE4_1:sse4.1 SSE4_2:sse4.2 POPCNT:popcnt
             AVX:avx AVX2:avx2 FMA:fma BMI:bmi BMI2:bmi2 AVX512F:avx512f
             AVX512BW:avx512bw AVX512CD:avx512cd AVX512DQ:avx512dq
             AVX512VL:avx512vl)
  string(REPLACE ":" ";" pair ${pair})
  list(GET pair 0 macro)
  list(GET pair 1 feature)
  if(remps_arch_macros MATCHES "#define __${macro}__ 1")
    list(APPEND REMPS_REQUIRED_CPU_FEATURES ${feature})
  endif()
endforeach()
string(REPLACE ";" "," REMPS_REQUIRED_CPU_FEATURES "${REMPS_REQUIRED_CPU_FEATURES}")
if(REMPS_RESOLVED_ARCH)
  set(REMPS_BUILD_ARCH_NAME ${REMPS_RESOLVED_ARCH})
else()
  set(REMPS_BUILD_ARCH_NAME "x86-64")
endif()

# With AVX, g++ 12 reports false -Warray-bounds errors inside Eigen's loads of
# fixed-size vectors (GCC PR 106247) and false -Wmaybe-uninitialized ones where
# it vectorises copies out of initialised arrays (GCC PR 105593), so those two
# warnings are off where AVX is on.
if(REMPS_RESOLVED_ARCH MATCHES "v3|v4|native|haswell|avx")
  list(APPEND REMPS_WARNINGS -Wno-array-bounds -Wno-maybe-uninitialized)
endif()
