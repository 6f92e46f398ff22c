// What made this program: the commit its sources were at (and whether
// tracked files differed from it), its compiler, build type and instruction
// set level. Run directories record it (provenance.txt, learner/runner), so
// that a stored result says which build produced it.
#ifndef REMPS_COMMON_BASE_BUILD_INFO_H_
#define REMPS_COMMON_BASE_BUILD_INFO_H_

#include <string>

namespace remps {

struct BuildInfo {
  const char* version;     // "0.1.0"
  const char* commit;      // a git commit id, or "unknown"
  bool dirty;              // tracked files differed from the commit
  const char* compiler;    // "GNU 12.2.0"
  const char* build_type;  // "Release"
  const char* arch;        // "x86-64-v4": what -march the build targets
};

const BuildInfo& GetBuildInfo();

// This machine's CPU as /proc/cpuinfo names it ("AMD EPYC 7B13"), and its
// logical CPU count; "unknown" where it cannot be read.
std::string HostCpu();

}  // namespace remps

#endif  // REMPS_COMMON_BASE_BUILD_INFO_H_
