// Rates and counts at a glance, as the monitor's views print them: 12.3 M,
// 456.7 k, 789.

#ifndef REMPS_DEPLOY_CLI_HUMAN_NUMBER_H_
#define REMPS_DEPLOY_CLI_HUMAN_NUMBER_H_

#include <fmt/format.h>

#include <string>

namespace remps {

inline std::string Human(double value) {
  if (value >= 1e9) return fmt::format("{:.2f} G", value / 1e9);
  if (value >= 1e6) return fmt::format("{:.2f} M", value / 1e6);
  if (value >= 1e3) return fmt::format("{:.1f} k", value / 1e3);
  return fmt::format("{:.0f}", value);
}

}  // namespace remps

#endif  // REMPS_DEPLOY_CLI_HUMAN_NUMBER_H_
