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

namespace {

std::string Mebibytes(uint64_t bytes) {
  return std::to_string((bytes + (1u << 20) - 1) >> 20) + " MiB";
}

}  // namespace

Status RequireRegularFile(const std::filesystem::path& path,
                          std::string_view what) {
  const std::string name = std::string(what) + " '" + path.string() + "'";
  std::error_code error;
  const std::filesystem::file_status status =
      std::filesystem::status(path, error);
  if (status.type() == std::filesystem::file_type::not_found)
    return NotFoundError(name + " does not exist");
  if (error) return IoError(name + " cannot be read: " + error.message());
  if (status.type() == std::filesystem::file_type::regular) return OkStatus();
  const char* kind =
      status.type() == std::filesystem::file_type::directory ? "a directory"
      : status.type() == std::filesystem::file_type::character ||
              status.type() == std::filesystem::file_type::block
          ? "a device"
      : status.type() == std::filesystem::file_type::fifo ? "a pipe"
      : status.type() == std::filesystem::file_type::socket
          ? "a socket"
          : "not a regular file";
  return InvalidArgumentError(name + " is " + kind + ", not a file");
}

Result<std::string> ReadRegularFile(const std::filesystem::path& path,
                                    uint64_t max_bytes, std::string_view what) {
  REMPS_RETURN_IF_ERROR(RequireRegularFile(path, what));
  const std::string name = std::string(what) + " '" + path.string() + "'";
  std::error_code error;
  const uint64_t size = std::filesystem::file_size(path, error);
  if (!error && size > max_bytes) {
    return OutOfRangeError(name + " is " + Mebibytes(size) +
                           ", more than the " + Mebibytes(max_bytes) + " a " +
                           std::string(what) + " may be");
  }
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) return IoError(name + " cannot be opened");
  std::string bytes;
  char buffer[1 << 16];
  size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, file)) > 0) {
    bytes.append(buffer, n);
    if (bytes.size() > max_bytes) break;  // it grew while being read
  }
  const bool failed = std::ferror(file) != 0;
  std::fclose(file);
  if (failed) return IoError(name + " cannot be read");
  if (bytes.size() > max_bytes) {
    return OutOfRangeError(name + " is larger than the " +
                           Mebibytes(max_bytes) + " a " + std::string(what) +
                           " may be");
  }
  return bytes;
}

}  // namespace remps
