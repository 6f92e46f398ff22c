#include "common/base/file_io.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <string>

namespace remps {

Status WriteFileAtomically(const std::filesystem::path& path,
                           std::string_view bytes) {
  // A temporary name of this writer's own: two processes may replace the
  // same file at once (the learner and the configurator both write bus.txt).
  static std::atomic<uint64_t> writes{0};
  const std::filesystem::path temporary = path.string() + "." +
                                          std::to_string(::getpid()) + "." +
                                          std::to_string(writes++) + ".tmp";
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (file == nullptr)
    return IoError("cannot write '" + temporary.string() + "'");
  bool written =
      std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size() &&
      std::fflush(file) == 0 && ::fsync(::fileno(file)) == 0;
  written = std::fclose(file) == 0 && written;
  std::error_code error;
  if (!written) {
    std::filesystem::remove(temporary, error);  // nothing half-written stays
    return IoError("writing '" + path.string() +
                   "' failed (disk full?); the file is unchanged");
  }
  std::filesystem::rename(temporary, path, error);
  if (error) {
    const std::string why = error.message();
    std::filesystem::remove(temporary, error);
    return IoError("cannot rename to '" + path.string() + "': " + why);
  }
  return OkStatus();
}

}  // namespace remps
