// Files the project writes and reads back (checkpoints, fitted models) carry
// a frame that makes damage visible: a magic naming the kind of file, the
// payload's length and its CRC-32 (zlib), then the payload. A reader refuses a
// file that is empty, of another kind, truncated, padded or whose checksum
// does not match, naming the file and what is wrong — so a flipped bit is
// never taken for data. CRC-32 detects every single-bit error and every burst
// of up to 32 bits.
//
//   bytes 0–7    magic (8 ASCII characters, e.g. "REMPSCKP")
//   bytes 8–15   payload length, little endian
//   bytes 16–19  CRC-32 of the payload, little endian
//   bytes 20–    payload

#ifndef REMPS_COMMON_BASE_CHECKSUMMED_FILE_H_
#define REMPS_COMMON_BASE_CHECKSUMMED_FILE_H_

#include <cstdint>
#include <filesystem>
#include <istream>
#include <ostream>
#include <string>
#include <string_view>

#include "common/base/status.h"

namespace remps {

// `magic` must be 8 characters. Written atomically (file_io.h).
Status WriteChecksummedFile(const std::filesystem::path& path,
                            std::string_view magic, std::string_view payload);

// The payload, or an error: kNotFound (no file), kIo (unreadable),
// kInvalidArgument (empty, another kind of file, or damaged: truncated,
// padded, checksum mismatch). `what` names the kind in messages ("checkpoint").
Result<std::string> ReadChecksummedFile(const std::filesystem::path& path,
                                        std::string_view magic,
                                        std::string_view what);

// Streams of checksummed records, for files written piece by piece and read
// back without loading them whole (transition recordings), as LevelDB's log
// frames its records:
//
//   bytes 0–3    payload length, little endian
//   bytes 4–7    CRC-32 of the length bytes and the payload, little endian
//   bytes 8–     payload
//
// Records larger than this are refused on read (and never written).
inline constexpr uint32_t kMaxChecksummedRecordBytes = 1u << 30;
// The most a whole checksummed file (a model, a checkpoint) may hold.
inline constexpr uint64_t kMaxChecksummedFileBytes = 1ull << 30;

Status AppendChecksummedRecord(std::ostream& out, std::string_view payload);

// Reads the next record into `payload`: true, or false at a clean end of the
// stream (no byte left). kInvalidArgument for a truncated record, an
// oversized length or a checksum mismatch, kIo for a failing stream; the
// message says what is damaged and the caller names the file.
Result<bool> ReadChecksummedRecord(std::istream& in, std::string& payload);

}  // namespace remps

#endif  // REMPS_COMMON_BASE_CHECKSUMMED_FILE_H_
