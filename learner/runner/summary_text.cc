#include "learner/runner/summary_text.h"

#include <fmt/format.h>

#include <cmath>

namespace remps {
namespace {

std::string Numbers(std::span<const double> values) {
  std::string text = "[";
  for (size_t i = 0; i < values.size(); ++i)
    text += (i ? ", " : "") + fmt::format("{:.6g}", values[i]);
  return text + "]";
}

// "12.3 at iteration 4".
std::string At(double value, uint64_t iteration) {
  return fmt::format("{:.6g} at iteration {}", value, iteration);
}

}  // namespace

std::string ReadableSummary(const state::RunSummary& summary,
                            std::span<const double> theta,
                            std::span<const double> omega, double wall_s) {
  const auto& config = summary.config();
  std::string text =
      fmt::format("run {} ({}): {}\n", summary.run_id(), config.name(),
                  summary.status().empty() ? "unknown" : summary.status());
  const int n = summary.iterations_size();
  uint64_t samples = 0;
  for (const auto& record : summary.iterations()) samples += record.samples();
  text += fmt::format("iterations  {}, {} transitions sampled, {:.1f} s\n", n,
                      samples, wall_s);
  if (n > 0) {
    const auto& first = summary.iterations(0);
    const auto& last = summary.iterations(n - 1);
    const auto* best = &first;
    for (const auto& record : summary.iterations())
      if (record.return_mean() > best->return_mean()) best = &record;
    text += fmt::format("return      first {}, last {}, best {}\n",
                        At(first.return_mean(), first.iteration()),
                        At(last.return_mean(), last.iteration()),
                        At(best->return_mean(), best->iteration()));
    if (last.has_j_exact()) {
      text +=
          fmt::format("exact J     {}\n", At(last.j_exact(), last.iteration()));
    }
  }
  text += fmt::format("final theta {}\nfinal omega {}\n", Numbers(theta),
                      Numbers(omega));
  text += "every iteration: metrics.csv; the whole record: summary.pb.txt\n";
  return text;
}

}  // namespace remps
