// Transition recordings: files of (ω, s, a, s', r) that actors write while they
// collect a data set for model fitting, and that the fitter streams back chunk
// by chunk without loading the file whole. The format is in idl/record.proto:
// a magic, a header, chunks and a footer that repeats the counts, each entry
// carrying a CRC-32, so a flipped bit anywhere and a file cut short — anywhere,
// even between two chunks — are detected and the file refused.
//
// Errors are values: a missing file, a foreign file, a malformed entry or a
// truncation is a Status naming the file and what was wrong.

#ifndef REMPS_COMMON_RECORD_TRANSITION_RECORD_H_
#define REMPS_COMMON_RECORD_TRANSITION_RECORD_H_

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "common/base/status.h"
#include "common/rollout/transition_batch.h"
#include "record.pb.h"

namespace remps {

// The largest dimension a recording may declare (a sanity bound against
// foreign or corrupt files).
inline constexpr uint32_t kMaxRecordDim = 4096;

class TransitionRecordWriter {
 public:
  // Creates (or replaces) `path` and writes the magic and `header`, whose
  // format_version is set here. Fails on a header without positive dims or an
  // unwritable path.
  static Result<TransitionRecordWriter> Create(
      const std::filesystem::path& path, record::RecordHeader header);

  TransitionRecordWriter(TransitionRecordWriter&&) = default;
  TransitionRecordWriter& operator=(TransitionRecordWriter&&) = default;
  // A writer destroyed without Close() leaves a file without its footer,
  // which readers reject as truncated.
  ~TransitionRecordWriter() = default;

  // Appends the transitions of `batch`, drawn under `omega`, as one chunk.
  // Fails if the dims differ from the header's, the batch is empty or the
  // writer was closed.
  Status Append(std::span<const double> omega, const TransitionBatch& batch);

  // Writes the footer and flushes; the file is complete after this.
  Status Close();

  uint64_t chunks() const { return chunks_; }
  uint64_t transitions() const { return transitions_; }

 private:
  TransitionRecordWriter(std::filesystem::path path,
                         record::RecordHeader header);
  Status WriteEntry(const record::RecordEntry& entry);

  std::filesystem::path path_;
  record::RecordHeader header_;
  std::unique_ptr<std::ofstream> out_;
  uint64_t chunks_ = 0, transitions_ = 0;
  bool closed_ = false;
};

// One chunk as read back: its configuration and its transitions.
struct RecordedChunk {
  std::vector<double> omega;
  std::optional<TransitionBatch> batch;
};

class TransitionRecordReader {
 public:
  // Opens `path` and reads its header.
  static Result<TransitionRecordReader> Open(const std::filesystem::path& path);

  TransitionRecordReader(TransitionRecordReader&&) noexcept;
  TransitionRecordReader& operator=(TransitionRecordReader&&) noexcept;
  ~TransitionRecordReader();

  const record::RecordHeader& header() const { return header_; }

  // Reads the next chunk into `chunk`; false once the footer was read and
  // found to match what came before it. An error for anything else: a
  // malformed or inconsistent chunk, a missing footer, data after the footer.
  Result<bool> Next(RecordedChunk& chunk);

 private:
  struct Stream;
  TransitionRecordReader(std::filesystem::path path,
                         std::unique_ptr<Stream> stream);
  std::unexpected<Error> Fail(const std::string& what) const;

  std::filesystem::path path_;
  std::unique_ptr<Stream> stream_;
  record::RecordHeader header_;
  uint64_t chunks_ = 0, transitions_ = 0;
  bool finished_ = false;
};

// Reads every chunk of every file in `paths` (which must agree on their
// header dims) and calls `visit(header, chunk)` for each. Stops at the first
// error, which names the file.
Status ForEachRecordedChunk(
    std::span<const std::filesystem::path> paths,
    const std::function<Status(const record::RecordHeader&,
                               const RecordedChunk&)>& visit);

}  // namespace remps

#endif  // REMPS_COMMON_RECORD_TRANSITION_RECORD_H_
