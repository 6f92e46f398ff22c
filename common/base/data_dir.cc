#include "common/base/data_dir.h"

#include <cstdlib>

namespace remps {

std::filesystem::path ExecutableDir() {
  std::error_code error;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::current_path() : self.parent_path();
}

std::filesystem::path DataDir() {
  if (const char* dir = std::getenv("REMPS_DATA_DIR"); dir && *dir)
    return dir;
  return (ExecutableDir() / ".." / "share" / "remps").lexically_normal();
}

}  // namespace remps
