// summary.txt: what a finished run came to, for a person to read — its
// status, how far it went, the first and last returns (and J where the model
// is exact), the final θ and ω and the wall time. The whole record
// (state::RunSummary, every iteration) is summary.pb.txt beside it, in
// protobuf's text format, for programs.

#ifndef REMPS_LEARNER_RUNNER_SUMMARY_TEXT_H_
#define REMPS_LEARNER_RUNNER_SUMMARY_TEXT_H_

#include <span>
#include <string>

#include "checkpoint.pb.h"

namespace remps {

std::string ReadableSummary(const state::RunSummary& summary,
                            std::span<const double> theta,
                            std::span<const double> omega, double wall_s);

}  // namespace remps

#endif  // REMPS_LEARNER_RUNNER_SUMMARY_TEXT_H_
