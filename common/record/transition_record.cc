#include "common/record/transition_record.h"

#include <algorithm>
#include <array>
#include <string>

#include "common/base/checksummed_file.h"
#include "common/base/file_io.h"

namespace remps {
namespace {

constexpr std::array<char, 8> kMagic = {'R', 'E', 'M', 'P', 'S', 'R', 'C', '2'};
// Recordings of format 1 had this magic and entries without checksums.
constexpr std::array<char, 8> kUnchecksummedMagic = {'R', 'E', 'M', 'P',
                                                     'S', 'R', 'E', 'C'};
constexpr uint32_t kFormatVersion = 2;

bool ValidDim(uint32_t dim) { return dim > 0 && dim <= kMaxRecordDim; }

std::string Dims(const record::RecordHeader& h) {
  return std::to_string(h.state_dim()) + "/" + std::to_string(h.action_dim()) +
         "/" + std::to_string(h.configuration_dim());
}

}  // namespace

// ------------------------------------------------------------------ writer

TransitionRecordWriter::TransitionRecordWriter(std::filesystem::path path,
                                               record::RecordHeader header)
    : path_(std::move(path)), header_(std::move(header)) {}

Result<TransitionRecordWriter> TransitionRecordWriter::Create(
    const std::filesystem::path& path, record::RecordHeader header) {
  if (!ValidDim(header.state_dim()) || !ValidDim(header.action_dim()) ||
      !ValidDim(header.configuration_dim())) {
    return InvalidArgumentError(
        "recording header: state, action and configuration dims must be in "
        "[1, " +
        std::to_string(kMaxRecordDim) + "], got " + Dims(header));
  }
  header.set_format_version(kFormatVersion);
  TransitionRecordWriter writer(path, std::move(header));
  writer.out_ =
      std::make_unique<std::ofstream>(path, std::ios::binary | std::ios::trunc);
  if (!*writer.out_) return IoError(path.string() + ": cannot create");
  writer.out_->write(kMagic.data(), kMagic.size());
  record::RecordEntry entry;
  *entry.mutable_header() = writer.header_;
  REMPS_RETURN_IF_ERROR(writer.WriteEntry(entry));
  return writer;
}

Status TransitionRecordWriter::WriteEntry(const record::RecordEntry& entry) {
  std::string bytes;
  if (!entry.SerializeToString(&bytes)) {
    return IoError(path_.string() + ": cannot serialise an entry");
  }
  const Status written = AppendChecksummedRecord(*out_, bytes);
  if (!written)
    return std::unexpected(written.error().WithContext(path_.string()));
  return OkStatus();
}

Status TransitionRecordWriter::Append(std::span<const double> omega,
                                      const TransitionBatch& batch) {
  if (closed_) return FailedPreconditionError(path_.string() + ": closed");
  if (batch.size() == 0) {
    return InvalidArgumentError(path_.string() + ": empty chunk");
  }
  if (batch.state_dim() != static_cast<int>(header_.state_dim()) ||
      batch.action_dim() != static_cast<int>(header_.action_dim()) ||
      omega.size() != header_.configuration_dim()) {
    return InvalidArgumentError(path_.string() + ": chunk dims " +
                                std::to_string(batch.state_dim()) + "/" +
                                std::to_string(batch.action_dim()) + "/" +
                                std::to_string(omega.size()) +
                                " differ from the header's " + Dims(header_));
  }
  record::RecordEntry entry;
  record::RecordChunk& chunk = *entry.mutable_chunk();
  const TransitionColumns c = batch.columns();
  chunk.mutable_omega()->Add(omega.begin(), omega.end());
  chunk.set_transitions(c.size);
  chunk.mutable_states()->Add(c.states.begin(), c.states.end());
  chunk.mutable_actions()->Add(c.actions.begin(), c.actions.end());
  chunk.mutable_next_states()->Add(c.next_states.begin(), c.next_states.end());
  chunk.mutable_rewards()->Add(c.rewards.begin(), c.rewards.end());
  chunk.mutable_done()->Add(c.done.begin(), c.done.end());
  chunk.mutable_episode_ids()->Add(c.episode_ids.begin(), c.episode_ids.end());
  REMPS_RETURN_IF_ERROR(WriteEntry(entry));
  ++chunks_;
  transitions_ += c.size;
  return OkStatus();
}

Status TransitionRecordWriter::Close() {
  if (closed_) return OkStatus();
  record::RecordEntry entry;
  entry.mutable_footer()->set_chunks(chunks_);
  entry.mutable_footer()->set_transitions(transitions_);
  REMPS_RETURN_IF_ERROR(WriteEntry(entry));
  out_->flush();
  out_->close();
  if (!*out_) return IoError(path_.string() + ": close failed");
  closed_ = true;
  return OkStatus();
}

// ------------------------------------------------------------------ reader

struct TransitionRecordReader::Stream {
  std::ifstream file;
  std::string entry_bytes;  // reused from entry to entry

  // The next entry; false at a clean end of the file.
  Result<bool> ReadEntry(record::RecordEntry& entry) {
    REMPS_ASSIGN_OR_RETURN(const bool more,
                           ReadChecksummedRecord(file, entry_bytes));
    if (!more) return false;
    if (!entry.ParseFromString(entry_bytes)) {
      return InvalidArgumentError(
          "malformed: an entry's checksum matches but its content does not "
          "parse");
    }
    return true;
  }
};

TransitionRecordReader::TransitionRecordReader(std::filesystem::path path,
                                               std::unique_ptr<Stream> stream)
    : path_(std::move(path)), stream_(std::move(stream)) {}
TransitionRecordReader::TransitionRecordReader(
    TransitionRecordReader&&) noexcept = default;
TransitionRecordReader& TransitionRecordReader::operator=(
    TransitionRecordReader&&) noexcept = default;
TransitionRecordReader::~TransitionRecordReader() = default;

std::unexpected<Error> TransitionRecordReader::Fail(
    const std::string& what) const {
  return InvalidArgumentError(path_.string() + ": " + what);
}

Result<TransitionRecordReader> TransitionRecordReader::Open(
    const std::filesystem::path& path) {
  // Read as a stream, entry by entry (each bounded): a device or a pipe would
  // never end.
  REMPS_RETURN_IF_ERROR(RequireRegularFile(path, "recording"));
  auto stream = std::make_unique<Stream>();
  stream->file.open(path, std::ios::binary);
  if (!stream->file) return IoError(path.string() + ": cannot open");
  std::array<char, kMagic.size()> magic{};
  stream->file.read(magic.data(), magic.size());
  const bool whole =
      stream->file.gcount() == static_cast<std::streamsize>(magic.size());
  if (whole && magic == kUnchecksummedMagic) {
    return InvalidArgumentError(
        path.string() +
        ": a recording of format 1, without checksums, which this build does "
        "not read; record the data again");
  }
  if (!whole || magic != kMagic) {
    return InvalidArgumentError(path.string() +
                                ": not a remps transition recording");
  }
  TransitionRecordReader reader(path, std::move(stream));
  record::RecordEntry entry;
  const Result<bool> header = reader.stream_->ReadEntry(entry);
  if (!header) {
    return std::unexpected(
        header.error().WithContext(path.string() + ": header"));
  }
  if (!*header || !entry.has_header()) {
    return reader.Fail("truncated or malformed header");
  }
  reader.header_ = entry.header();
  const record::RecordHeader& h = reader.header_;
  if (h.format_version() != kFormatVersion) {
    return reader.Fail("format version " + std::to_string(h.format_version()) +
                       " (this build reads " + std::to_string(kFormatVersion) +
                       ")");
  }
  if (!ValidDim(h.state_dim()) || !ValidDim(h.action_dim()) ||
      !ValidDim(h.configuration_dim())) {
    return reader.Fail("header dims " + Dims(h) + " are out of range");
  }
  return reader;
}

Result<bool> TransitionRecordReader::Next(RecordedChunk& out) {
  if (finished_) return false;
  record::RecordEntry entry;
  const Result<bool> read = stream_->ReadEntry(entry);
  if (!read) {
    return std::unexpected(
        read.error().WithContext(path_.string() + ": entry after " +
                                 std::to_string(chunks_) + " chunks"));
  }
  if (!*read) {
    return Fail("truncated: the footer is missing after " +
                std::to_string(chunks_) + " chunks");
  }
  if (entry.has_footer()) {
    if (entry.footer().chunks() != chunks_ ||
        entry.footer().transitions() != transitions_) {
      return Fail("footer counts " + std::to_string(entry.footer().chunks()) +
                  " chunks / " + std::to_string(entry.footer().transitions()) +
                  " transitions, read " + std::to_string(chunks_) + " / " +
                  std::to_string(transitions_));
    }
    if (stream_->file.peek() != std::ifstream::traits_type::eof()) {
      return Fail("data after the footer");
    }
    finished_ = true;
    return false;
  }
  if (!entry.has_chunk()) {
    return Fail("a second header");
  }
  const record::RecordChunk& c = entry.chunk();
  const uint64_t n = c.transitions();
  const uint64_t sd = header_.state_dim(), ad = header_.action_dim();
  const std::string where = "chunk " + std::to_string(chunks_) + ": ";
  if (n == 0 || static_cast<uint64_t>(c.rewards_size()) != n ||
      static_cast<uint64_t>(c.states_size()) != n * sd ||
      static_cast<uint64_t>(c.next_states_size()) != n * sd ||
      static_cast<uint64_t>(c.actions_size()) != n * ad ||
      static_cast<uint64_t>(c.done_size()) != n ||
      static_cast<uint64_t>(c.episode_ids_size()) != n) {
    return Fail(where + "column lengths do not match its " + std::to_string(n) +
                " transitions");
  }
  if (static_cast<uint32_t>(c.omega_size()) != header_.configuration_dim()) {
    return Fail(where + "omega has " + std::to_string(c.omega_size()) +
                " values, the header says " +
                std::to_string(header_.configuration_dim()));
  }
  TransitionBatch::OwnedColumns columns;
  columns.states.assign(c.states().begin(), c.states().end());
  columns.actions.assign(c.actions().begin(), c.actions().end());
  columns.next_states.assign(c.next_states().begin(), c.next_states().end());
  columns.rewards.assign(c.rewards().begin(), c.rewards().end());
  columns.log_probs.assign(n, 0.0f);
  columns.done.reserve(n);
  for (const uint32_t d : c.done()) {
    if (d > static_cast<uint32_t>(DoneFlag::kBudgetCut)) {
      return Fail(where + "unknown done flag " + std::to_string(d));
    }
    columns.done.push_back(static_cast<uint8_t>(d));
  }
  columns.episode_ids.assign(c.episode_ids().begin(), c.episode_ids().end());
  out.omega.assign(c.omega().begin(), c.omega().end());
  out.batch = TransitionBatch::FromColumns(
      static_cast<int>(sd), static_cast<int>(ad), std::move(columns));
  if (!out.batch) {
    return Fail(where + "inconsistent columns");
  }
  ++chunks_;
  transitions_ += n;
  return true;
}

Status ForEachRecordedChunk(
    std::span<const std::filesystem::path> paths,
    const std::function<Status(const record::RecordHeader&,
                               const RecordedChunk&)>& visit) {
  std::optional<record::RecordHeader> first;
  for (const std::filesystem::path& path : paths) {
    REMPS_ASSIGN_OR_RETURN(TransitionRecordReader reader,
                           TransitionRecordReader::Open(path));
    const record::RecordHeader& h = reader.header();
    if (!first) {
      first = h;
    } else if (h.state_dim() != first->state_dim() ||
               h.action_dim() != first->action_dim() ||
               h.configuration_dim() != first->configuration_dim() ||
               h.environment() != first->environment()) {
      return InvalidArgumentError(
          path.string() + ": recorded " + h.environment() + " " + Dims(h) +
          ", the first file " + first->environment() + " " + Dims(*first));
    }
    RecordedChunk chunk;
    while (true) {
      REMPS_ASSIGN_OR_RETURN(const bool more, reader.Next(chunk));
      if (!more) break;
      REMPS_RETURN_IF_ERROR(visit(h, chunk));
    }
  }
  return OkStatus();
}

}  // namespace remps
