#include "common/rollout/transition_batch.h"

namespace remps {

TransitionBatch::TransitionBatch(int state_dim, int action_dim, size_t capacity)
    : state_dim_(state_dim),
      action_dim_(action_dim),
      capacity_(capacity),
      states_(capacity * state_dim),
      actions_(capacity * action_dim),
      next_states_(capacity * state_dim),
      rewards_(capacity),
      log_probs_(capacity),
      done_(capacity),
      episode_ids_(capacity) {
  REMPS_CHECK(state_dim > 0 && action_dim > 0);
}

}  // namespace remps
