#include "common/transport/dds/transition_blocks.h"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <string>

#include "common/transport/dds/conversions.h"

namespace remps {
namespace {

// Whether transition t's s' equals transition t + 1's s, bit for bit: only
// then is it left out of the block.
bool NextStateFollows(const TransitionColumns& c, size_t t, size_t sd) {
  return std::memcmp(c.next_states.data() + t * sd,
                     c.states.data() + (t + 1) * sd, sd * sizeof(float)) == 0;
}

template <typename T>
void Append(std::vector<T>& to, const T* from, size_t count) {
  to.insert(to.end(), from, from + count);
}

std::string Describe(const wire::TransitionBlock& b) {
  return "block " + std::to_string(b.part()) + " of " +
         std::to_string(b.parts()) + " of batch " +
         std::to_string(b.sequence_number()) + " from actor " +
         std::to_string(b.actor_id());
}

// Whether the rows of a block whose header passed CheckHeader agree with the
// values sent: the last row has its s', and the marked rows' s' fill the rest.
Status CheckRows(const wire::TransitionBlock& b) {
  const size_t n = b.num_transitions(), sd = b.state_dim();
  const auto& done = b.done();  // an out-of-line accessor: called once
  size_t explicit_rows = 0;
  for (size_t i = 0; i < n; ++i)
    explicit_rows += (done[i] & kExplicitNextState) != 0;
  if ((done[n - 1] & kExplicitNextState) == 0) {
    return InvalidArgumentError(Describe(b) +
                                ": its last row has no next state");
  }
  const uint64_t expected =
      static_cast<uint64_t>(n) * (sd + b.action_dim() + 2) +
      static_cast<uint64_t>(explicit_rows) * sd;
  if (expected != b.num_values()) {
    return InvalidArgumentError(
        Describe(b) + ": " + std::to_string(b.num_values()) +
        " values where its rows need " + std::to_string(expected));
  }
  return OkStatus();
}

Status CheckHeader(const wire::TransitionBlock& b) {
  const uint64_t n = b.num_transitions(), sd = b.state_dim(),
                 ad = b.action_dim();
  if (n == 0 || n > kBlockRows || sd == 0 || sd > kMaxWireDim || ad == 0 ||
      ad > kMaxWireDim || b.parts() == 0 || b.parts() > kMaxWireTransitions ||
      b.part() >= b.parts() || b.run_id_length() > kBlockRunId ||
      b.num_values() > kBlockValues) {
    return OutOfRangeError("transition block header is absurd: " + Describe(b) +
                           ", " + std::to_string(n) +
                           " transitions of state dim " + std::to_string(sd) +
                           " and action dim " + std::to_string(ad) + ", " +
                           std::to_string(b.num_values()) + " values");
  }
  return OkStatus();
}

bool SameBatch(const BatchMessage& header, int state_dim, int action_dim,
               uint32_t parts, const wire::TransitionBlock& b) {
  return header.actor_id == b.actor_id() &&
         header.sequence_number == b.sequence_number() &&
         header.policy_version == b.policy_version() &&
         header.configuration_version == b.configuration_version() &&
         header.run_id.size() == b.run_id_length() &&
         std::equal(header.run_id.begin(), header.run_id.end(),
                    b.run_id().begin()) &&
         static_cast<uint32_t>(state_dim) == b.state_dim() &&
         static_cast<uint32_t>(action_dim) == b.action_dim() &&
         parts == b.parts();
}

// Appends a checked block's rows to `c`; s' of a row not marked explicit is
// the next row's s. Whole-column copies only (no zero-filled growth): s' is
// the states shifted by a row, then the explicit rows written over it.
void AppendRows(const wire::TransitionBlock& b,
                TransitionBatch::OwnedColumns& c) {
  const size_t n = b.num_transitions(), sd = b.state_dim(), ad = b.action_dim();
  const auto& done = b.done();
  const float* v = b.values().data();
  const float* states = v;
  Append(c.states, states, n * sd);
  v += n * sd;
  Append(c.actions, v, n * ad);
  v += n * ad;
  Append(c.rewards, v, n);
  v += n;
  Append(c.log_probs, v, n);
  v += n;
  const float* explicit_next = v;
  const size_t first = c.next_states.size();
  Append(c.next_states, states + sd, (n - 1) * sd);
  Append(c.next_states, explicit_next, sd);  // placeholder for the last row
  float* next = c.next_states.data() + first;
  for (size_t i = 0; i < n; ++i) {
    if (done[i] & kExplicitNextState) {
      std::memcpy(next + i * sd, explicit_next, sd * sizeof(float));
      explicit_next += sd;
    }
  }
  const size_t first_done = c.done.size();
  Append(c.done, done.data(), n);
  for (size_t i = first_done; i < c.done.size(); ++i)
    c.done[i] &= static_cast<uint8_t>(~kExplicitNextState);
  // The wire's ids are unsigned long long, the batch's uint64_t: the same
  // width, distinct types, so they are converted rather than aliased.
  c.episode_ids.insert(c.episode_ids.end(), b.episode_id().begin(),
                       b.episode_id().begin() + n);
}

}  // namespace

Result<std::vector<BlockRange>> PlanBlocks(const BatchMessage& message) {
  if (message.run_id.size() > kBlockRunId) {
    return InvalidArgumentError("run id '" + message.run_id +
                                "' is longer than a transition block's " +
                                std::to_string(kBlockRunId) + " characters");
  }
  const TransitionColumns c = message.batch.columns();
  const size_t sd = message.batch.state_dim(), ad = message.batch.action_dim();
  const size_t row = sd + ad + 2;  // s, a, reward, log-probability
  if (row + sd > kBlockValues) {
    return OutOfRangeError("a transition of state dim " + std::to_string(sd) +
                           " and action dim " + std::to_string(ad) +
                           " does not fit a transition block");
  }
  std::vector<BlockRange> ranges;
  for (size_t begin = 0; begin < c.size;) {
    // Rows [begin, begin + rows), `explicit_rows` of all but the last with
    // their s' sent; the last always has it.
    size_t rows = 1, explicit_rows = 0;
    while (begin + rows < c.size && rows < kBlockRows) {
      const size_t last = begin + rows - 1;
      const size_t with_next =
          explicit_rows + (NextStateFollows(c, last, sd) ? 0 : 1);
      if ((rows + 1) * row + (with_next + 1) * sd > kBlockValues) break;
      explicit_rows = with_next;
      ++rows;
    }
    ranges.push_back({begin, begin + rows});
    begin += rows;
  }
  return ranges;
}

void EncodeBlock(const BatchMessage& m, const BlockRange& range, uint32_t part,
                 uint32_t parts, wire::TransitionBlock& out) {
  const TransitionColumns c = m.batch.columns();
  const size_t sd = m.batch.state_dim(), ad = m.batch.action_dim();
  const size_t b = range.begin, n = range.end - range.begin;
  out.policy_version(m.policy_version);
  out.configuration_version(m.configuration_version);
  out.sequence_number(m.sequence_number);
  out.actor_id(m.actor_id);
  out.part(part);
  out.parts(parts);
  out.num_transitions(static_cast<uint32_t>(n));
  out.state_dim(static_cast<uint32_t>(sd));
  out.action_dim(static_cast<uint32_t>(ad));
  out.run_id_length(static_cast<uint32_t>(m.run_id.size()));
  std::copy(m.run_id.begin(), m.run_id.end(), out.run_id().begin());
  // The header before the rows: a reader that copies a sample this writer
  // reuses meanwhile sees the header change (dds_bus.cc).
  std::atomic_thread_fence(std::memory_order_release);
  float* v = out.values().data();
  v = std::copy_n(c.states.data() + b * sd, n * sd, v);
  v = std::copy_n(c.actions.data() + b * ad, n * ad, v);
  v = std::copy_n(c.rewards.data() + b, n, v);
  v = std::copy_n(c.log_probs.data() + b, n, v);
  for (size_t t = b; t < range.end; ++t) {
    const bool explicit_next =
        t + 1 == range.end || !NextStateFollows(c, t, sd);
    out.done()[t - b] =
        c.done[t] | (explicit_next ? kExplicitNextState : uint8_t{0});
    if (explicit_next) v = std::copy_n(c.next_states.data() + t * sd, sd, v);
  }
  std::copy_n(c.episode_ids.data() + b, n, out.episode_id().begin());
  out.num_values(static_cast<uint32_t>(v - out.values().data()));
}

TransitionBatch::OwnedColumns BlockAssembler::FreshColumns() {
  if (spare_.empty()) return {};
  TransitionBatch::OwnedColumns c = std::move(spare_.back());
  spare_.pop_back();
  for (auto* column :
       {&c.states, &c.actions, &c.next_states, &c.rewards, &c.log_probs})
    column->clear();
  c.done.clear();
  c.episode_ids.clear();
  return c;
}

void BlockAssembler::Drop(const WriterId& writer) {
  if (auto it = partial_.find(writer); it != partial_.end()) {
    Recycle(std::move(it->second.columns));
    partial_.erase(it);
  }
}

void BlockAssembler::Recycle(TransitionBatch::OwnedColumns&& spare) {
  spare_.push_back(std::move(spare));
}

std::optional<Result<BatchMessage>> BlockAssembler::Add(
    const wire::TransitionBlock& block, const WriterId& writer) {
  auto fail = [&](Status status) -> std::optional<Result<BatchMessage>> {
    Drop(writer);
    return Result<BatchMessage>(std::unexpected(status.error()));
  };
  if (Status header = CheckHeader(block); !header) return fail(header);
  if (Status rows = CheckRows(block); !rows) return fail(rows);

  auto it = partial_.find(writer);
  if (block.part() == 0) {
    Drop(writer);
    Partial fresh{
        .header = {.run_id = std::string(block.run_id().data(),
                                         block.run_id_length()),
                   .actor_id = block.actor_id(),
                   .policy_version = block.policy_version(),
                   .configuration_version = block.configuration_version(),
                   .sequence_number = block.sequence_number()},
        .parts = block.parts(),
        .state_dim = static_cast<int>(block.state_dim()),
        .action_dim = static_cast<int>(block.action_dim()),
        .columns = FreshColumns()};
    it = partial_.emplace(writer, std::move(fresh)).first;
  } else if (it == partial_.end() || it->second.next_part != block.part() ||
             !SameBatch(it->second.header, it->second.state_dim,
                        it->second.action_dim, it->second.parts, block)) {
    return fail(InvalidArgumentError(
        Describe(block) + " does not continue the blocks before it"));
  }
  Partial& p = it->second;
  if (p.columns.rewards.size() + block.num_transitions() >
      kMaxWireTransitions) {
    return fail(OutOfRangeError(
        "batch " + std::to_string(block.sequence_number()) + " from actor " +
        std::to_string(block.actor_id()) + " is longer than the wire allows"));
  }
  AppendRows(block, p.columns);
  if (++p.next_part < p.parts) return std::nullopt;

  std::optional<TransitionBatch> batch = TransitionBatch::FromColumns(
      p.state_dim, p.action_dim, std::move(p.columns));
  REMPS_CHECK(batch.has_value());  // every block's rows were checked
  BatchMessage message = std::move(p.header);
  message.batch = std::move(*batch);
  partial_.erase(it);
  return Result<BatchMessage>(std::move(message));
}

}  // namespace remps
