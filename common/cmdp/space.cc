#include "common/cmdp/space.h"

#include <cmath>
#include <sstream>

#include "common/base/check.h"

namespace remps {
namespace {

std::string Num(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

}  // namespace

Space::Space(Kind kind, int dim, int num_values, std::vector<double> low,
             std::vector<double> high)
    : kind_(kind),
      dim_(dim),
      num_values_(num_values),
      low_(std::move(low)),
      high_(std::move(high)) {}

Space Space::Discrete(int num_values) {
  REMPS_CHECK(num_values > 0);
  return Space(Kind::kDiscrete, 1, num_values, {0.0}, {num_values - 1.0});
}

Space Space::OneHot(int num_values) {
  REMPS_CHECK(num_values > 0);
  return Space(Kind::kOneHot, num_values, num_values,
               std::vector<double>(num_values, 0.0),
               std::vector<double>(num_values, 1.0));
}

Space Space::Box(std::vector<double> low, std::vector<double> high) {
  REMPS_CHECK(low.size() == high.size() && !low.empty());
  for (size_t i = 0; i < low.size(); ++i) REMPS_CHECK(low[i] <= high[i]);
  const int dim = static_cast<int>(low.size());
  return Space(Kind::kBox, dim, 0, std::move(low), std::move(high));
}

Status Space::Validate(std::span<const double> x, std::string_view what) const {
  const std::string name(what);
  if (static_cast<int>(x.size()) != dim_) {
    return InvalidArgumentError(name + " has " + std::to_string(x.size()) +
                                " values; expected " + std::to_string(dim_));
  }
  for (int i = 0; i < dim_; ++i) {
    if (!std::isfinite(x[i])) {
      return InvalidArgumentError(name + "[" + std::to_string(i) +
                                  "] is not finite (" + Num(x[i]) + ")");
    }
  }
  switch (kind_) {
    case Kind::kDiscrete:
      if (x[0] != std::floor(x[0]) || x[0] < 0 || x[0] >= num_values_) {
        return OutOfRangeError(name + " " + Num(x[0]) + " is not one of the " +
                               std::to_string(num_values_) + " values 0.." +
                               std::to_string(num_values_ - 1));
      }
      return OkStatus();
    case Kind::kOneHot: {
      int ones = 0;
      for (int i = 0; i < dim_; ++i) {
        if (x[i] != 0.0 && x[i] != 1.0) {
          return OutOfRangeError(name + "[" + std::to_string(i) +
                                 "] = " + Num(x[i]) + " in a one-hot vector");
        }
        ones += x[i] == 1.0;
      }
      if (ones != 1) {
        return OutOfRangeError(name + " is not one-hot (" +
                               std::to_string(ones) + " ones)");
      }
      return OkStatus();
    }
    case Kind::kBox:
      for (int i = 0; i < dim_; ++i) {
        if (x[i] < low_[i] || x[i] > high_[i]) {
          return OutOfRangeError(name + "[" + std::to_string(i) +
                                 "] = " + Num(x[i]) + " is outside [" +
                                 Num(low_[i]) + ", " + Num(high_[i]) + "]");
        }
      }
      return OkStatus();
  }
  return OkStatus();
}

int Space::IndexOf(std::span<const double> x) const {
  REMPS_DCHECK(is_finite());
  if (kind_ == Kind::kDiscrete) return static_cast<int>(x[0]);
  for (int i = 0; i < dim_; ++i) {
    if (x[i] > 0.5) return i;
  }
  return 0;
}

void Space::ElementAt(int index, std::span<double> x) const {
  REMPS_DCHECK(is_finite() && index >= 0 && index < num_values_);
  if (kind_ == Kind::kDiscrete) {
    x[0] = index;
    return;
  }
  for (int i = 0; i < dim_; ++i) x[i] = i == index ? 1.0 : 0.0;
}

std::string Space::DebugString() const {
  switch (kind_) {
    case Kind::kDiscrete:
      return "Discrete(" + std::to_string(num_values_) + ")";
    case Kind::kOneHot:
      return "OneHot(" + std::to_string(num_values_) + ")";
    case Kind::kBox:
      return "Box(" + std::to_string(dim_) + ")";
  }
  return "?";
}

Status ConfigurationSpace::Validate(std::span<const double> omega) const {
  if (static_cast<int>(omega.size()) != dim()) {
    return InvalidArgumentError("omega has " + std::to_string(omega.size()) +
                                " values; this environment has " +
                                std::to_string(dim()) +
                                " configuration parameters");
  }
  for (int i = 0; i < dim(); ++i) {
    if (!std::isfinite(omega[i])) {
      return InvalidArgumentError("omega[" + std::to_string(i) + "] (" +
                                  names[i] + ") is not finite (" +
                                  Num(omega[i]) + ")");
    }
    if (omega[i] < low[i] || omega[i] > high[i]) {
      return OutOfRangeError("omega[" + std::to_string(i) + "] (" + names[i] +
                             ") = " + Num(omega[i]) + " is outside [" +
                             Num(low[i]) + ", " + Num(high[i]) + "]");
    }
  }
  return OkStatus();
}

}  // namespace remps
