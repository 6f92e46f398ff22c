#include "common/base/file_io.h"

#include <unistd.h>

#include <cstdio>

namespace remps {

Status WriteFileAtomically(const std::filesystem::path& path,
                           std::string_view bytes) {
  const std::filesystem::path temporary = path.string() + ".tmp";
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (file == nullptr)
    return IoError("cannot write '" + temporary.string() + "'");
  const bool written =
      std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size() &&
      std::fflush(file) == 0 && ::fsync(::fileno(file)) == 0;
  std::fclose(file);
  if (!written)
    return IoError("writing '" + temporary.string() + "' failed (disk full?)");
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error)
    return IoError("cannot rename to '" + path.string() +
                   "': " + error.message());
  return OkStatus();
}

}  // namespace remps
