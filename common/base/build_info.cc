#include "common/base/build_info.h"

#include <fstream>
#include <thread>

#include "build_commit.h"  // generated: REMPS_BUILD_COMMIT, REMPS_BUILD_DIRTY

namespace remps {

const BuildInfo& GetBuildInfo() {
  static const BuildInfo info{.version = REMPS_VERSION,
                              .commit = REMPS_BUILD_COMMIT,
                              .dirty = REMPS_BUILD_DIRTY,
                              .compiler = REMPS_COMPILER,
                              .build_type = REMPS_BUILD_TYPE,
                              .arch = REMPS_BUILD_ARCH};
  return info;
}

std::string HostCpu() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line, model = "unknown";
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) == 0 &&
        line.find(':') != std::string::npos) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  }
  return model + ", " + std::to_string(std::thread::hardware_concurrency()) +
         " logical CPUs";
}

}  // namespace remps
