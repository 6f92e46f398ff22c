# The instruction set the build targets (REMPS_ARCH, a -march value).
#
# "host", the default, picks x86-64-v3 (AVX2 and FMA) where the building machine
# runs it and the x86-64 baseline elsewhere. The projections' batched arithmetic
# is bound by exp and log, which Eigen vectorises 3.3× faster with AVX2 and FMA
# than with the baseline's SSE2 (docs/performance.md). A build for other
# machines (a package) names the oldest one it must run on:
#   cmake -DREMPS_ARCH=x86-64 …     every x86-64 CPU
#   cmake -DREMPS_ARCH=x86-64-v3 …  Haswell (2013) and later
# Results differ between instruction sets in the last bits (FMA rounds once),
# not otherwise.

include_guard(GLOBAL)
include(CheckCXXSourceRuns)

set(REMPS_ARCH "host" CACHE STRING
    "-march for the build: host (x86-64-v3 where the build machine has it), or a -march value")

if(REMPS_ARCH STREQUAL "host")
  set(CMAKE_REQUIRED_FLAGS "-march=x86-64-v3")
  check_cxx_source_runs([=[
    int main() {
      __builtin_cpu_init();
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") ? 0 : 1;
    }]=] REMPS_HOST_HAS_X86_64_V3)
  unset(CMAKE_REQUIRED_FLAGS)
  if(REMPS_HOST_HAS_X86_64_V3)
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

# With AVX, g++ 12 reports false -Warray-bounds errors inside Eigen's loads of
# fixed-size vectors (GCC PR 106247) and false -Wmaybe-uninitialized ones where
# it vectorises copies out of initialised arrays (GCC PR 105593), so those two
# warnings are off where AVX is on.
if(REMPS_RESOLVED_ARCH MATCHES "v3|v4|native|haswell|avx")
  list(APPEND REMPS_WARNINGS -Wno-array-bounds -Wno-maybe-uninitialized)
endif()
