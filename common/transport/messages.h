// The transport-free view of the messages that cross process boundaries. Cores
// (actor, learner, configurator) see only these; the DDS adapter
// (common/transport/dds) converts them to and from the wire types of
// idl/remps_topics.idl.

#ifndef REMPS_COMMON_TRANSPORT_MESSAGES_H_
#define REMPS_COMMON_TRANSPORT_MESSAGES_H_

#include <cstdint>
#include <string>
#include <vector>

#include "common/rollout/transition_batch.h"

namespace remps {

struct BatchMessage {
  std::string run_id;
  uint32_t actor_id = 0;
  uint64_t policy_version = 0;
  uint64_t configuration_version = 0;
  uint64_t sequence_number = 0;
  TransitionBatch batch{1, 1, 0};
};

struct ParameterMessage {
  std::string run_id;
  uint64_t version = 0;
  std::vector<double> theta;
};

}  // namespace remps

#endif  // REMPS_COMMON_TRANSPORT_MESSAGES_H_
