// Refuses to start on a CPU that lacks an instruction set extension this
// build was compiled for, naming what is missing — instead of dying of
// SIGILL (exit 132) with no message somewhere in start-up. Linked into every
// executable (and the Python module) as an object of its own and compiled for
// the x86-64 baseline, so that the check itself runs anywhere; it runs as a
// constructor of the highest priority, before the other static initialisers,
// which are compiled for the build's level and may already use its
// instructions. REMPS_REQUIRED_CPU_FEATURES lists the build's features in
// __builtin_cpu_supports' names (cmake/RempsArch.cmake derives it from the
// compiler's macros for -march=REMPS_ARCH).

#include <unistd.h>

#include <cstdio>
#include <cstring>

namespace {

#ifndef REMPS_REQUIRED_CPU_FEATURES
#define REMPS_REQUIRED_CPU_FEATURES ""
#endif
#ifndef REMPS_BUILD_ARCH
#define REMPS_BUILD_ARCH "the compiler's default"
#endif

// __builtin_cpu_supports takes a literal: one test per name it may be asked.
bool Supports(const char* feature) {
  static constexpr struct {
    const char* name;
    bool (*test)();
  } kTests[] = {
      {"sse3", [] { return __builtin_cpu_supports("sse3") != 0; }},
      {"ssse3", [] { return __builtin_cpu_supports("ssse3") != 0; }},
      {"sse4.1", [] { return __builtin_cpu_supports("sse4.1") != 0; }},
      {"sse4.2", [] { return __builtin_cpu_supports("sse4.2") != 0; }},
      {"popcnt", [] { return __builtin_cpu_supports("popcnt") != 0; }},
      {"avx", [] { return __builtin_cpu_supports("avx") != 0; }},
      {"avx2", [] { return __builtin_cpu_supports("avx2") != 0; }},
      {"fma", [] { return __builtin_cpu_supports("fma") != 0; }},
      {"bmi", [] { return __builtin_cpu_supports("bmi") != 0; }},
      {"bmi2", [] { return __builtin_cpu_supports("bmi2") != 0; }},
      {"avx512f", [] { return __builtin_cpu_supports("avx512f") != 0; }},
      {"avx512bw", [] { return __builtin_cpu_supports("avx512bw") != 0; }},
      {"avx512cd", [] { return __builtin_cpu_supports("avx512cd") != 0; }},
      {"avx512dq", [] { return __builtin_cpu_supports("avx512dq") != 0; }},
      {"avx512vl", [] { return __builtin_cpu_supports("avx512vl") != 0; }},
  };
  for (const auto& test : kTests)
    if (std::strcmp(test.name, feature) == 0) return test.test();
  return true;  // a feature this guard cannot test is not held against the CPU
}

__attribute__((constructor(101))) void RefuseAnOlderCpu() {
  __builtin_cpu_init();
  char missing[256] = "";
  char feature[32];
  const char* next = REMPS_REQUIRED_CPU_FEATURES;
  while (*next != '\0') {
    const char* end = std::strchr(next, ',');
    const size_t length =
        end ? static_cast<size_t>(end - next) : std::strlen(next);
    if (length > 0 && length < sizeof feature) {
      std::memcpy(feature, next, length);
      feature[length] = '\0';
      if (!Supports(feature)) {
        if (missing[0] != '\0')
          std::strncat(missing, ", ",
                       sizeof missing - std::strlen(missing) - 1);
        std::strncat(missing, feature,
                     sizeof missing - std::strlen(missing) - 1);
      }
    }
    if (end == nullptr) break;
    next = end + 1;
  }
  if (missing[0] == '\0') return;
  std::fprintf(stderr,
               "remps: this build was compiled for -march=%s, and this CPU "
               "lacks %s; use a build for an older level (cmake "
               "-DREMPS_ARCH=x86-64-v2, or x86-64 for every x86-64 CPU)\n",
               REMPS_BUILD_ARCH, missing);
  std::fflush(stderr);
  _exit(2);
}

}  // namespace
