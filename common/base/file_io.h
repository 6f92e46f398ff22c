// Writing a file so that a reader never sees it half-written: the bytes go to
// PATH.tmp, are flushed to disk, and replace PATH by a rename (atomic on one
// file system). A crash leaves the old file or the new one, never a torn one.
// Reading one with a bound: a path a user gives may name a device (/dev/zero
// never ends), a FIFO or a file far larger than anything of its kind.

#ifndef REMPS_COMMON_BASE_FILE_IO_H_
#define REMPS_COMMON_BASE_FILE_IO_H_

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "common/base/status.h"

namespace remps {

// Fails naming the file (and "disk full?" when the write itself fails).
Status WriteFileAtomically(const std::filesystem::path& path,
                           std::string_view bytes);

// Whether `path` (its target, for a link) is a regular file; the error names
// `what` and the path and says what it is instead (kInvalidArgument), or that
// it does not exist (kNotFound).
Status RequireRegularFile(const std::filesystem::path& path,
                          std::string_view what);

// The whole content of the regular file `path`, of at most `max_bytes`
// (kOutOfRange naming the sizes when it is larger, as it is while being read).
Result<std::string> ReadRegularFile(const std::filesystem::path& path,
                                    uint64_t max_bytes, std::string_view what);

}  // namespace remps

#endif  // REMPS_COMMON_BASE_FILE_IO_H_
