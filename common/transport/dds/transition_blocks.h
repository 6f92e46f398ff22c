// Transition batches as fixed-size blocks (wire::TransitionBlock in
// idl/remps_topics.idl): the batch wire of a run on one machine without
// security, which Fast DDS delivers by data-sharing with loans on both ends,
// so that a batch is written once into the writer's shared pool and read once
// out of it. A batch becomes one block per BlockRange (more where it exceeds a
// block); within a block, a transition's s' is sent only where it differs from
// the next transition's s, so s' costs nothing within an episode.
//
// Encoding is exact: DecodeBlocks(EncodeBlock(...)) gives back the same
// columns, bit for bit. BlockAssembler checks the shape of what arrives —
// every count within the block's arrays, parts in order and consistent — before
// it copies anything, with the same error codes as FromWire
// (conversions.h); the meaning is checked by ValidateBatch afterwards, as for
// the other wire.

#ifndef REMPS_COMMON_TRANSPORT_DDS_TRANSITION_BLOCKS_H_
#define REMPS_COMMON_TRANSPORT_DDS_TRANSITION_BLOCKS_H_

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "common/base/status.h"
#include "common/transport/messages.h"
#include "remps_topics.h"

namespace remps {

// A block's capacities, as the IDL gives them.
template <typename Array>
inline constexpr size_t kCapacityOf =
    std::tuple_size_v<std::remove_cvref_t<Array>>;
inline constexpr size_t kBlockRows =
    kCapacityOf<decltype(std::declval<wire::TransitionBlock&>().done())>;
inline constexpr size_t kBlockValues =
    kCapacityOf<decltype(std::declval<wire::TransitionBlock&>().values())>;
inline constexpr size_t kBlockRunId =
    kCapacityOf<decltype(std::declval<wire::TransitionBlock&>().run_id())>;

// Bit of a block's done byte that marks a row whose s' is sent explicitly.
inline constexpr uint8_t kExplicitNextState = 0x80;

// Transitions [begin, end) of a batch, sent as one block.
struct BlockRange {
  size_t begin = 0;
  size_t end = 0;
};

// Splits `message` into blocks that each fit kBlockRows rows and
// kBlockValues values, greedily in order (one block for every batch
// the learner assigns on one machine). Fails (kOutOfRange) if a single
// transition does not fit a block (state and action dims far beyond any
// environment of remps) or the run id is longer than a block holds.
Result<std::vector<BlockRange>> PlanBlocks(const BatchMessage& message);

// Writes transitions `range` of `message` into `out` as part `part` of
// `parts`. Precondition: `range` is one of PlanBlocks(message)'s.
void EncodeBlock(const BatchMessage& message, const BlockRange& range,
                 uint32_t part, uint32_t parts, wire::TransitionBlock& out);

// Reassembles the batches of every writer from their blocks, in the order
// each writer sent them. Add() returns the batch a block completes, nothing
// for a block that only begins or continues one, or an error for a malformed
// block (which also drops what that writer had begun). A part 0 always starts
// a new batch: a writer that resends a batch after a failed write is heard
// out again.
class BlockAssembler {
 public:
  using WriterId = std::array<uint8_t, 16>;

  std::optional<Result<BatchMessage>> Add(const wire::TransitionBlock& block,
                                          const WriterId& writer);
  // Forgets what `writer` had begun (a block that turned out to be unsound
  // after Add).
  void Drop(const WriterId& writer);
  // Storage of a spent batch, reused for a batch to come.
  void Recycle(TransitionBatch::OwnedColumns&& spare);
  // Writers with a batch begun and not finished.
  size_t pending() const { return partial_.size(); }

 private:
  struct Partial {
    BatchMessage header;  // run, actor, versions, sequence; batch unused
    uint32_t parts = 0;
    uint32_t next_part = 0;
    int state_dim = 0;
    int action_dim = 0;
    TransitionBatch::OwnedColumns columns;
  };
  TransitionBatch::OwnedColumns FreshColumns();

  std::map<WriterId, Partial> partial_;
  std::vector<TransitionBatch::OwnedColumns> spare_;
};

}  // namespace remps

#endif  // REMPS_COMMON_TRANSPORT_DDS_TRANSITION_BLOCKS_H_
