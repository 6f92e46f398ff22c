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

uint32_t Crc32(std::string_view prefix, std::string_view bytes) {
  uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(prefix.data()),
                    static_cast<uInt>(prefix.size()));
  return static_cast<uint32_t>(
      crc32_combine(crc, Crc32(bytes), static_cast<z_off_t>(bytes.size())));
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
  REMPS_ASSIGN_OR_RETURN(const std::string bytes,
                         ReadRegularFile(path, kMaxChecksummedFileBytes, what));
  if (bytes.empty()) return InvalidArgumentError(name + " is empty");
  if (bytes.size() < kHeaderSize ||
      std::string_view(bytes).substr(0, kMagicSize) != magic) {
    return InvalidArgumentError(name + " is not a " + std::string(what) +
                                " file (its header is not " +
                                std::string(magic) + ")");
  }
  const uint64_t length = GetLittleEndian(bytes, kMagicSize, 8);
  if (length != bytes.size() - kHeaderSize) {
    return InvalidArgumentError(name + " is damaged: its header announces " +
                                std::to_string(length) +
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

Status AppendChecksummedRecord(std::ostream& out, std::string_view payload) {
  if (payload.size() > kMaxChecksummedRecordBytes) {
    return InvalidArgumentError("a record of " +
                                std::to_string(payload.size()) +
                                " bytes is over the limit of " +
                                std::to_string(kMaxChecksummedRecordBytes));
  }
  std::string frame;
  PutLittleEndian(payload.size(), 4, frame);
  PutLittleEndian(Crc32(frame, payload), 4, frame);
  out.write(frame.data(), static_cast<std::streamsize>(frame.size()));
  out.write(payload.data(), static_cast<std::streamsize>(payload.size()));
  if (!out) return IoError("write failed");
  return OkStatus();
}

Result<bool> ReadChecksummedRecord(std::istream& in, std::string& payload) {
  std::string frame(8, '\0');
  in.read(frame.data(), 8);
  if (in.bad()) return IoError("read failed");
  if (in.gcount() == 0) return false;
  if (in.gcount() != 8) {
    return InvalidArgumentError("truncated: a record's frame is cut short");
  }
  const uint64_t length = GetLittleEndian(frame, 0, 4);
  if (length > kMaxChecksummedRecordBytes) {
    return InvalidArgumentError("damaged: a record announces " +
                                std::to_string(length) + " bytes");
  }
  // Grown piece by piece, so that a damaged length costs no more memory than
  // the bytes the file really holds.
  payload.clear();
  while (payload.size() < length) {
    const size_t held = payload.size();
    const size_t piece = std::min<size_t>(length - held, 1u << 20);
    payload.resize(held + piece);
    in.read(payload.data() + held, static_cast<std::streamsize>(piece));
    if (in.bad()) return IoError("read failed");
    if (static_cast<size_t>(in.gcount()) != piece) {
      return InvalidArgumentError("truncated: a record of " +
                                  std::to_string(length) + " bytes holds " +
                                  std::to_string(held + in.gcount()));
    }
  }
  const uint32_t expected = static_cast<uint32_t>(GetLittleEndian(frame, 4, 4));
  if (Crc32(std::string_view(frame).substr(0, 4), payload) != expected) {
    return InvalidArgumentError(
        "damaged: a record's checksum does not match its content");
  }
  return true;
}

}  // namespace remps
