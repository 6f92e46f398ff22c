#include "common/base/checksummed_file.h"

#include <zlib.h>

#include <cstdint>
#include <fstream>
#include <iterator>

#include "common/base/check.h"
#include "common/base/file_io.h"

namespace remps {
namespace {

constexpr size_t kMagicSize = 8, kHeaderSize = 20;

uint32_t Crc32(std::string_view bytes) {
  uLong crc = crc32(0L, Z_NULL, 0);
  // zlib takes lengths as uInt: feed large payloads in pieces.
  for (size_t at = 0; at < bytes.size();) {
    const size_t n = std::min<size_t>(bytes.size() - at, 1u << 30);
    crc = crc32(crc, reinterpret_cast<const Bytef*>(bytes.data() + at),
                static_cast<uInt>(n));
    at += n;
  }
  return static_cast<uint32_t>(crc);
}

void PutLittleEndian(uint64_t value, int bytes, std::string& out) {
  for (int i = 0; i < bytes; ++i)
    out.push_back(static_cast<char>((value >> (8 * i)) & 0xff));
}

uint64_t GetLittleEndian(std::string_view in, size_t at, int bytes) {
  uint64_t value = 0;
  for (int i = 0; i < bytes; ++i)
    value |= static_cast<uint64_t>(static_cast<uint8_t>(in[at + i])) << (8 * i);
  return value;
}

}  // namespace

Status WriteChecksummedFile(const std::filesystem::path& path,
                            std::string_view magic, std::string_view payload) {
  REMPS_CHECK(magic.size() == kMagicSize);
  std::string framed(magic);
  PutLittleEndian(payload.size(), 8, framed);
  PutLittleEndian(Crc32(payload), 4, framed);
  framed.append(payload);
  return WriteFileAtomically(path, framed);
}

Result<std::string> ReadChecksummedFile(const std::filesystem::path& path,
                                        std::string_view magic,
                                        std::string_view what) {
  const std::string name = std::string(what) + " '" + path.string() + "'";
  std::error_code error;
  if (!std::filesystem::exists(path, error))
    return NotFoundError(name + " does not exist");
  std::ifstream in(path, std::ios::binary);
  if (!in) return IoError(name + " cannot be opened");
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  if (in.bad()) return IoError(name + " cannot be read");
  if (bytes.empty()) return InvalidArgumentError(name + " is empty");
  if (bytes.size() < kHeaderSize ||
      std::string_view(bytes).substr(0, kMagicSize) != magic) {
    return InvalidArgumentError(name + " is not a " + std::string(what) +
                                " file (its header is not " +
                                std::string(magic) + ")");
  }
  const uint64_t length = GetLittleEndian(bytes, kMagicSize, 8);
  if (length != bytes.size() - kHeaderSize) {
    return InvalidArgumentError(
        name + " is damaged: its header announces " + std::to_string(length) +
        " bytes of content, it holds " +
        std::to_string(bytes.size() - kHeaderSize));
  }
  std::string payload = bytes.substr(kHeaderSize);
  const uint32_t expected =
      static_cast<uint32_t>(GetLittleEndian(bytes, kMagicSize + 8, 4));
  if (Crc32(payload) != expected) {
    return InvalidArgumentError(name +
                                " is damaged: its checksum does not match "
                                "its content");
  }
  return payload;
}

}  // namespace remps
