// Adam (Kingma & Ba, 2015) for maximisation or minimisation of a flat parameter
// vector, with its moments exposed so that a checkpoint can carry them and a
// resumed run continues exactly.

#ifndef REMPS_COMMON_MATH_ADAM_H_
#define REMPS_COMMON_MATH_ADAM_H_

#include <cstdint>
#include <span>
#include <vector>

#include "common/base/status.h"

namespace remps {

struct AdamOptions {
  double learning_rate = 1e-2;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double epsilon = 1e-8;
};

class Adam {
 public:
  Adam(int num_params, const AdamOptions& options);

  // Moves x along the ascent direction of `gradient` (use −∇ to minimise).
  // Preconditions: sizes equal num_params; gradient finite.
  void AscentStep(std::span<const double> gradient, std::span<double> x);

  uint64_t steps() const { return steps_; }
  const std::vector<double>& first_moment() const { return m_; }
  const std::vector<double>& second_moment() const { return v_; }
  // Fails unless both moments have num_params finite entries (v ≥ 0).
  Status Restore(std::vector<double> first, std::vector<double> second,
                 uint64_t steps);

 private:
  AdamOptions options_;
  std::vector<double> m_, v_;
  uint64_t steps_ = 0;
};

}  // namespace remps

#endif  // REMPS_COMMON_MATH_ADAM_H_
