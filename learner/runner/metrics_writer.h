// metrics.csv of a run directory: one row per iteration, flushed as it is
// written so that a crash loses at most the row being written. Columns, in this
// order:
//   iteration, samples, episodes, return_mean, length_mean, reward_mean,
//   j_exact, primal, eta, kl, ess, theta_0 … theta_{d-1} (or theta_norm when d
//   > 16), omega_0 … omega_{k-1}, collection_s, optimisation_s, projection_s,
//   wall_s
// Unknown values (j_exact where no closed form exists, η for G(PO)MDP) are
// empty.

#ifndef REMPS_LEARNER_RUNNER_METRICS_WRITER_H_
#define REMPS_LEARNER_RUNNER_METRICS_WRITER_H_

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/base/status.h"
#include "common/cmdp/space.h"

namespace remps {

struct MetricsRow {
  uint64_t iteration = 0;
  uint64_t samples = 0;
  uint64_t episodes = 0;
  double return_mean = NAN;
  double length_mean = NAN;
  double reward_mean = NAN;
  std::optional<double> j_exact;
  double primal = NAN, eta = NAN, kl = NAN, ess = NAN;
  std::vector<double> theta, omega;
  double collection_s = 0, optimisation_s = 0, projection_s = 0, wall_s = 0;
  int projection_evaluations = 0;  // status.csv only
};

// Theta columns are listed one by one up to this many parameters.
inline constexpr int kMaxThetaColumns = 16;

class MetricsWriter {
 public:
  // Creates (or, with `append`, continues) the file. Fails if it cannot be
  // opened.
  static Result<MetricsWriter> Open(const std::filesystem::path& path,
                                    int theta_dim, int omega_dim, bool append);

  Status Write(const MetricsRow& row);

  static std::string Header(int theta_dim, int omega_dim);

 private:
  MetricsWriter(std::ofstream out, int theta_dim, int omega_dim)
      : out_(std::move(out)), theta_dim_(theta_dim), omega_dim_(omega_dim) {}

  std::ofstream out_;
  int theta_dim_, omega_dim_;
};

// metrics.csv's companion, configuration.csv in the same directory: what each
// omega_k column is — the environment's name for that coordinate of ω
// (force_magnitude, a Python class's friction), its unit (empty where none is
// declared), its bounds and its default —
// so that plots and readers label ω by name. Written atomically, whole.
inline constexpr char kConfigurationColumnsFile[] = "configuration.csv";
Status WriteConfigurationColumns(const std::filesystem::path& dir,
                                 const ConfigurationSpace& space);

}  // namespace remps

#endif  // REMPS_LEARNER_RUNNER_METRICS_WRITER_H_
