// State, action and configuration spaces. An element of any space is a flat
// span of doubles, so that batches, the wire and the optimisers see one
// representation:
//   kDiscrete(n): one coordinate holding an integer in {0, …, n-1};
//   kOneHot(n):   n coordinates, exactly one of them 1 (finite states shown to
//   policies); kBox:         `dim` real coordinates, each within [low_i,
//   high_i] (±inf allowed).

#ifndef REMPS_COMMON_CMDP_SPACE_H_
#define REMPS_COMMON_CMDP_SPACE_H_

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "common/base/status.h"

namespace remps {

class Space {
 public:
  enum class Kind { kDiscrete, kOneHot, kBox };

  static Space Discrete(int num_values);
  static Space OneHot(int num_values);
  // Precondition: low.size() == high.size(), low_i <= high_i.
  static Space Box(std::vector<double> low, std::vector<double> high);

  Kind kind() const { return kind_; }
  bool is_finite() const { return kind_ != Kind::kBox; }
  // Number of doubles in one element.
  int dim() const { return dim_; }
  // Number of elements of a finite space.
  int num_values() const { return num_values_; }
  const std::vector<double>& low() const { return low_; }
  const std::vector<double>& high() const { return high_; }

  // Checks the size, finiteness and range of `x`; `what` names x in the message
  // ("action", "omega").
  Status Validate(std::span<const double> x, std::string_view what) const;

  // The index of an element of a finite space. Precondition: Validate(x)
  // succeeded.
  int IndexOf(std::span<const double> x) const;
  // Writes element `index` of a finite space into x (size dim()).
  void ElementAt(int index, std::span<double> x) const;

  std::string DebugString() const;

 private:
  Space(Kind kind, int dim, int num_values, std::vector<double> low,
        std::vector<double> high);

  Kind kind_;
  int dim_;
  int num_values_;
  std::vector<double> low_, high_;
};

// The configuration space Ω of a Conf-MDP: a box with named coordinates.
struct ConfigurationSpace {
  std::vector<std::string> names;
  std::vector<double> low, high;
  std::vector<double> default_value;
  // Each coordinate's unit ("N"; "" where it has none), for labels; empty
  // where the environment declares no units.
  std::vector<std::string> units;

  int dim() const { return static_cast<int>(names.size()); }
  // Checks size, finiteness and bounds; messages name the coordinate.
  Status Validate(std::span<const double> omega) const;
};

}  // namespace remps

#endif  // REMPS_COMMON_CMDP_SPACE_H_
