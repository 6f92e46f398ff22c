#include "deploy/cli/throughput_verdict.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace remps {
namespace {

struct Stage {
  const char* name;
  double seconds;
};

// simulation, transport, publication, optimisation, projection.
std::array<Stage, 5> Stages(const IterationSplit& s) {
  const double gathering = std::max(0.0, s.collection_s - s.publication_s);
  const double simulating =
      std::isnan(s.simulating_share)
          ? gathering
          : gathering * std::clamp(s.simulating_share, 0.0, 1.0);
  return {{{"simulation", simulating},
           {"transport", gathering - simulating},
           {"publication", s.publication_s},
           {"optimisation", s.optimisation_s},
           {"projection", s.projection_s}}};
}

double Wall(const IterationSplit& s) {
  return s.collection_s + s.optimisation_s + s.projection_s;
}

}  // namespace

std::string StageShares(const IterationSplit& split) {
  const double wall = Wall(split);
  if (wall <= 0) return "no iteration yet";
  std::string out;
  for (const Stage& stage : Stages(split)) {
    out += fmt::format("{}{} {:.0f}%", out.empty() ? "" : "  ", stage.name,
                       100 * stage.seconds / wall);
  }
  return out;
}

std::string ThroughputVerdict(const IterationSplit& split) {
  if (split.waiting_for_configurator_s > 0) {
    return fmt::format(
        "held by the configurator: no decision on ω for {:.0f} s (is it "
        "running? does it wait for `remps approve`?)",
        split.waiting_for_configurator_s);
  }
  const double wall = Wall(split);
  if (wall <= 0) return "no iteration yet";
  const auto stages = Stages(split);
  const Stage& top = *std::max_element(
      stages.begin(), stages.end(),
      [](const Stage& a, const Stage& b) { return a.seconds < b.seconds; });
  const double share = 100 * top.seconds / wall;
  const std::string name = top.name;
  if (name == "simulation") {
    return fmt::format(
        "bound by simulation ({:.0f}% of each iteration): more actors (on "
        "free cores) would help",
        share);
  }
  if (name == "transport") {
    return fmt::format(
        "bound by transport ({:.0f}% of each iteration: the learner "
        "collects while the actors wait): more actors would not help",
        share);
  }
  if (name == "publication") {
    return fmt::format(
        "bound by publication ({:.0f}% of each iteration: proposing ω, the "
        "configurator's decision, publishing θ): more actors would not help",
        share);
  }
  return fmt::format(
      "bound by the learner's {} ({:.0f}% of each iteration): more actors "
      "would not help",
      name, share);
}

}  // namespace remps
