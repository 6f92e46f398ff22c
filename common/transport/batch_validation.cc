#include "common/transport/batch_validation.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <optional>

namespace remps {
namespace {

BatchVerdict Reject(BatchRejection kind, std::string reason) {
  return {.accepted = false, .rejection = kind, .reason = std::move(reason)};
}

// Branch-free over the whole column, so that it vectorises (an early exit
// per value does not): a float is finite unless its exponent bits are all
// set.
bool AllFinite(std::span<const float> values) {
  uint32_t non_finite = 0;
  for (const float v : values) {
    non_finite |= (std::bit_cast<uint32_t>(v) & 0x7f800000u) == 0x7f800000u;
  }
  return non_finite == 0;
}

// Whether every value is a valid discrete action in [0, n): whole and in
// range (NaN fails both comparisons). Branch-free, as above.
bool AllDiscreteActions(std::span<const float> actions, float n) {
  uint32_t invalid = 0;
  for (const float a : actions) {
    invalid |= !(a >= 0.0f) | !(a < n) | (a != std::floor(a));
  }
  return invalid == 0;
}

// The first transition whose action is not in `space` (box actions are not
// range-checked: a Gaussian policy's actions are unbounded).
std::optional<size_t> FirstActionOutOfRange(const TransitionBatch& b,
                                            const Space& space) {
  if (space.kind() == Space::Kind::kBox) return std::nullopt;
  if (space.kind() == Space::Kind::kDiscrete) {
    const float n = static_cast<float>(space.num_values());
    const std::span<const float> actions = b.columns().actions;
    if (AllDiscreteActions(actions, n)) return std::nullopt;
    for (size_t i = 0; i < actions.size(); ++i) {
      const float a = actions[i];
      if (!(a >= 0 && a < n && a == std::floor(a))) return i;
    }
    return std::nullopt;
  }
  std::vector<double> action(b.action_dim());
  for (size_t i = 0; i < b.size(); ++i) {
    std::copy(b.action(i).begin(), b.action(i).end(), action.begin());
    if (!space.Validate(action, "action")) return i;
  }
  return std::nullopt;
}

}  // namespace

std::string_view BatchRejectionName(BatchRejection rejection) {
  switch (rejection) {
    case BatchRejection::kUnknownRun:
      return "unknown run id";
    case BatchRejection::kWrongDimensions:
      return "wrong dimensions";
    case BatchRejection::kNonFinite:
      return "non-finite values";
    case BatchRejection::kActionOutOfRange:
      return "action out of range";
    case BatchRejection::kStaleVersion:
      return "stale version";
    case BatchRejection::kFutureVersion:
      return "future version";
    case BatchRejection::kRepeatedSequence:
      return "repeated sequence number";
    case BatchRejection::kAbsurdSize:
      return "absurd size";
    case BatchRejection::kMalformedEpisode:
      return "malformed episode";
    case BatchRejection::kUnassigned:
      return "unassigned episodes";
    case BatchRejection::kImpersonation:
      return "impersonation";
  }
  return "unknown";
}

namespace {

using Check = std::optional<BatchVerdict>;  // a rejection, or nothing

Check CheckHeader(const BatchMessage& m, const BatchExpectation& expected,
                  const std::map<uint32_t, uint64_t>& last_sequence,
                  const std::string& who) {
  if (m.run_id != expected.run_id) {
    return Reject(BatchRejection::kUnknownRun,
                  who + " is for run '" + m.run_id + "'");
  }
  const uint64_t p = m.policy_version, c = m.configuration_version;
  const std::string versions =
      who + " has versions " + std::to_string(p) + "/" + std::to_string(c);
  if (p < expected.policy_version || c < expected.configuration_version)
    return Reject(BatchRejection::kStaleVersion, versions);
  if (p > expected.policy_version || c > expected.configuration_version)
    return Reject(BatchRejection::kFutureVersion, versions);
  const auto last = last_sequence.find(m.actor_id);
  if (last != last_sequence.end() && m.sequence_number <= last->second) {
    return Reject(
        BatchRejection::kRepeatedSequence,
        who + " comes after sequence number " + std::to_string(last->second));
  }
  return std::nullopt;
}

Check CheckShape(const TransitionBatch& b, const BatchExpectation& expected,
                 const std::string& who) {
  if (b.size() == 0 || b.size() > expected.max_transitions) {
    return Reject(BatchRejection::kAbsurdSize,
                  who + " has " + std::to_string(b.size()) + " transitions");
  }
  const EnvSpec& spec = *expected.spec;
  if (b.state_dim() != spec.observation_space.dim() ||
      b.action_dim() != spec.action_space.dim()) {
    return Reject(BatchRejection::kWrongDimensions,
                  who + " has states of " + std::to_string(b.state_dim()) +
                      " and actions of " + std::to_string(b.action_dim()) +
                      " values");
  }
  return std::nullopt;
}

Check CheckValues(const TransitionBatch& b, const Space& action_space,
                  const std::string& who) {
  // Whole columns at a time (this runs on every batch of the learner's ingest
  // path); the rare failure is then located for the message.
  const TransitionColumns columns = b.columns();
  if (!AllFinite(columns.states) || !AllFinite(columns.next_states) ||
      !AllFinite(columns.actions) || !AllFinite(columns.rewards) ||
      !AllFinite(columns.log_probs)) {
    size_t i = 0;
    while (i < b.size() && AllFinite(b.state(i)) &&
           AllFinite(b.next_state(i)) && AllFinite(b.action(i)) &&
           std::isfinite(b.reward(i)) && std::isfinite(b.behaviour_log_prob(i)))
      ++i;
    return Reject(BatchRejection::kNonFinite,
                  who + " transition " + std::to_string(i) + " is not finite");
  }
  uint8_t largest_done = 0;  // one vectorised pass; the loop names the first
  for (const uint8_t done : columns.done)
    largest_done = std::max(largest_done, done);
  for (size_t i = 0;
       largest_done > static_cast<uint8_t>(DoneFlag::kBudgetCut) &&
       i < b.size();
       ++i) {
    if (columns.done[i] > static_cast<uint8_t>(DoneFlag::kBudgetCut)) {
      return Reject(BatchRejection::kWrongDimensions,
                    who + " transition " + std::to_string(i) +
                        " has an unknown done flag");
    }
  }
  if (const auto out_of_range = FirstActionOutOfRange(b, action_space)) {
    std::vector<double> action(b.action(*out_of_range).begin(),
                               b.action(*out_of_range).end());
    const Status valid = action_space.Validate(action, "action");
    return Reject(
        BatchRejection::kActionOutOfRange,
        who + " transition " + std::to_string(*out_of_range) + ": " +
            (valid ? std::string("out of range") : valid.error().message()));
  }
  return std::nullopt;
}

// Actors simulate whole episodes: each run of one episode id ends with a
// terminal or time-limit step, has no such step before, and is no longer than
// the step limit.
Check CheckEpisodes(const TransitionBatch& b, int max_episode_steps,
                    const std::string& who) {
  const size_t max_steps = static_cast<size_t>(std::max(max_episode_steps, 1));
  for (size_t i = 0; i < b.size();) {
    size_t j = i;
    while (j < b.size() && b.episode_id(j) == b.episode_id(i)) ++j;
    bool ends = b.done(j - 1) == DoneFlag::kTerminal ||
                b.done(j - 1) == DoneFlag::kTimeLimit;
    for (size_t k = i; ends && k + 1 < j; ++k)
      ends = b.done(k) == DoneFlag::kRunning;
    if (!ends || j - i > max_steps) {
      return Reject(BatchRejection::kMalformedEpisode,
                    who + " episode " + std::to_string(b.episode_id(i)) + " (" +
                        std::to_string(j - i) +
                        " transitions) is not one whole episode");
    }
    i = j;
  }
  return std::nullopt;
}

}  // namespace

BatchVerdict ValidateBatch(const BatchMessage& m,
                           const BatchExpectation& expected,
                           const std::map<uint32_t, uint64_t>& last_sequence) {
  const std::string who = "batch " + std::to_string(m.sequence_number) +
                          " of actor " + std::to_string(m.actor_id);
  const EnvSpec& spec = *expected.spec;
  if (Check rejected = CheckHeader(m, expected, last_sequence, who))
    return *rejected;
  if (Check rejected = CheckShape(m.batch, expected, who)) return *rejected;
  if (Check rejected = CheckValues(m.batch, spec.action_space, who))
    return *rejected;
  if (Check rejected = CheckEpisodes(m.batch, spec.max_episode_steps, who))
    return *rejected;
  return {.accepted = true};
}

}  // namespace remps
