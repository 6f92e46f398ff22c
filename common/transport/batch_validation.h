// Validation of transition batches received from actors, before anything of
// them can enter a sample set. Every rejection has a kind, so that the learner
// can count them and log each kind once, and a message that says what was
// wrong.

#ifndef REMPS_COMMON_TRANSPORT_BATCH_VALIDATION_H_
#define REMPS_COMMON_TRANSPORT_BATCH_VALIDATION_H_

#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include "common/cmdp/conf_mdp.h"
#include "common/transport/messages.h"

namespace remps {

enum class BatchRejection {
  kUnknownRun,
  kWrongDimensions,
  kNonFinite,
  kActionOutOfRange,
  kStaleVersion,
  kFutureVersion,
  kRepeatedSequence,
  kAbsurdSize,
  kMalformedEpisode,  // an episode that does not end, ends twice or is too long
  kUnassigned,  // episodes the learner did not assign to this actor (checked by
                // the learner)
  kImpersonation,  // an actor id already used by another writer (checked by the
                   // learner)
};

inline constexpr BatchRejection kAllBatchRejections[] = {
    BatchRejection::kUnknownRun,       BatchRejection::kWrongDimensions,
    BatchRejection::kNonFinite,        BatchRejection::kActionOutOfRange,
    BatchRejection::kStaleVersion,     BatchRejection::kFutureVersion,
    BatchRejection::kRepeatedSequence, BatchRejection::kAbsurdSize,
    BatchRejection::kMalformedEpisode, BatchRejection::kUnassigned,
    BatchRejection::kImpersonation};

std::string_view BatchRejectionName(BatchRejection rejection);

// What the learner expects of the batches of the current iteration.
struct BatchExpectation {
  std::string run_id;
  uint64_t policy_version = 0;
  uint64_t configuration_version = 0;
  size_t max_transitions = 0;  // per batch
  const EnvSpec* spec = nullptr;
};

struct BatchVerdict {
  bool accepted = false;
  BatchRejection rejection = BatchRejection::kUnknownRun;
  std::string reason;
};

// Checks a batch against the expectation and the sequence numbers accepted so
// far per actor. The caller records message.sequence_number in `last_sequence`
// once it takes the batch (it may still refuse it for reasons of its own).
BatchVerdict ValidateBatch(const BatchMessage& message,
                           const BatchExpectation& expected,
                           const std::map<uint32_t, uint64_t>& last_sequence);

}  // namespace remps

#endif  // REMPS_COMMON_TRANSPORT_BATCH_VALIDATION_H_
