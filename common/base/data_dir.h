// Where the running executable and the shipped data (tracks, DDS profiles,
// configs) are. The build tree and an installation share one layout —
// executables in <root>/bin, data in <root>/share/remps — so that nothing
// depends on the source tree a binary was built from.

#ifndef REMPS_COMMON_BASE_DATA_DIR_H_
#define REMPS_COMMON_BASE_DATA_DIR_H_

#include <filesystem>

namespace remps {

// The directory of the running executable (/proc/self/exe), or the current
// directory if that cannot be read.
std::filesystem::path ExecutableDir();

// $REMPS_DATA_DIR if set, else ExecutableDir()/../share/remps.
std::filesystem::path DataDir();

}  // namespace remps

#endif  // REMPS_COMMON_BASE_DATA_DIR_H_
