// Writing a file so that a reader never sees it half-written: the bytes go to
// PATH.tmp, are flushed to disk, and replace PATH by a rename (atomic on one
// file system). A crash leaves the old file or the new one, never a torn one.

#ifndef REMPS_COMMON_BASE_FILE_IO_H_
#define REMPS_COMMON_BASE_FILE_IO_H_

#include <filesystem>
#include <string_view>

#include "common/base/status.h"

namespace remps {

// Fails naming the file (and "disk full?" when the write itself fails).
Status WriteFileAtomically(const std::filesystem::path& path,
                           std::string_view bytes);

}  // namespace remps

#endif  // REMPS_COMMON_BASE_FILE_IO_H_
