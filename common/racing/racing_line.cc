#include "common/racing/racing_line.h"

#include <algorithm>
#include <cmath>

namespace remps {
namespace {

constexpr int kCoarsestLevel = 4;    // spacing × 2⁴ on the first pass
constexpr int kMaxSweeps = 3000;     // per level
constexpr double kConverged = 1e-4;  // m: the largest change of a sweep

// The centreline of one level: positions and left normals every
// length / n metres.
struct Centreline {
  std::vector<double> x, y, nx, ny;
};

Centreline SampleCentreline(const Track& track, int n) {
  Centreline c;
  c.x.resize(n), c.y.resize(n), c.nx.resize(n), c.ny.resize(n);
  for (int i = 0; i < n; ++i) {
    double heading;
    track.PoseAt(track.length() * i / n, &c.x[i], &c.y[i], &heading);
    c.nx[i] = -std::sin(heading);
    c.ny[i] = std::cos(heading);
  }
  return c;
}

// Offsets at n points from those at the previous level's points (periodic,
// linear in distance).
std::vector<double> Resample(const std::vector<double>& coarse, int n) {
  std::vector<double> fine(n);
  const int m = static_cast<int>(coarse.size());
  for (int i = 0; i < n; ++i) {
    const double at = static_cast<double>(i) * m / n;
    const int k = static_cast<int>(at);
    const double t = at - k;
    fine[i] = (1 - t) * coarse[k % m] + t * coarse[(k + 1) % m];
  }
  return fine;
}

// Coordinate descent on Σ|P(i−1) − 2P(i) + P(i+1)|² with P(i) = C(i) +
// o(i)·n(i) and |o(i)| ≤ limit: with the others fixed, the best P(i) is
// (4(P(i−1) + P(i+1)) − P(i−2) − P(i+2)) / 6, whose offset is exact along n(i)
// because the objective is isotropic in P(i).
void Smooth(const Centreline& c, double limit, std::vector<double>& o) {
  const int n = static_cast<int>(o.size());
  auto px = [&](int i) {
    i = (i + n) % n;
    return c.x[i] + o[i] * c.nx[i];
  };
  auto py = [&](int i) {
    i = (i + n) % n;
    return c.y[i] + o[i] * c.ny[i];
  };
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    double largest = 0;
    for (int i = 0; i < n; ++i) {
      const double bx =
          (4 * (px(i - 1) + px(i + 1)) - px(i - 2) - px(i + 2)) / 6;
      const double by =
          (4 * (py(i - 1) + py(i + 1)) - py(i - 2) - py(i + 2)) / 6;
      const double best = std::clamp(
          (bx - c.x[i]) * c.nx[i] + (by - c.y[i]) * c.ny[i], -limit, limit);
      largest = std::max(largest, std::abs(best - o[i]));
      o[i] = best;
    }
    if (largest < kConverged) break;
  }
}

}  // namespace

Result<RacingLine> RacingLine::Plan(const Track& track, double margin,
                                    double spacing) {
  const double limit = track.width() / 2 - margin;
  if (!(limit > 0)) {
    return InvalidArgumentError(
        "a racing line needs a road wider than twice its margin of " +
        std::to_string(margin) + " m (the road is " +
        std::to_string(track.width()) + " m wide)");
  }
  if (!(spacing >= 0.5 && spacing <= track.length() / 16)) {
    return InvalidArgumentError(
        "the racing line's spacing must be in [0.5 m, a sixteenth of the lap]");
  }
  const int n =
      std::max(16, static_cast<int>(std::round(track.length() / spacing)));
  std::vector<double> offsets(8, 0.0);
  for (int level = kCoarsestLevel; level >= 0; --level) {
    const int points = std::max(8, n >> level);
    offsets = Resample(offsets, points);
    Smooth(SampleCentreline(track, points), limit, offsets);
  }

  RacingLine line;
  line.spacing_ = track.length() / n;
  line.offset_ = std::move(offsets);
  const Centreline c = SampleCentreline(track, n);
  line.x_.resize(n), line.y_.resize(n);
  for (int i = 0; i < n; ++i) {
    line.x_[i] = c.x[i] + line.offset_[i] * c.nx[i];
    line.y_[i] = c.y[i] + line.offset_[i] * c.ny[i];
  }
  line.curvature_.resize(n), line.step_length_.resize(n);
  for (int i = 0; i < n; ++i) {
    const int prev = (i + n - 1) % n, next = (i + 1) % n;
    const double ax = line.x_[i] - line.x_[prev],
                 ay = line.y_[i] - line.y_[prev];
    const double bx = line.x_[next] - line.x_[i],
                 by = line.y_[next] - line.y_[i];
    const double cx = line.x_[next] - line.x_[prev],
                 cy = line.y_[next] - line.y_[prev];
    const double a = std::hypot(ax, ay), b = std::hypot(bx, by),
                 chord = std::hypot(cx, cy);
    // Menger curvature of the three points: 2·sin(turn) / chord.
    line.curvature_[i] = 2 * (ax * by - ay * bx) / (a * b * chord);
    line.step_length_[i] = b;
    line.length_ += b;
  }
  return line;
}

int RacingLine::IndexAt(double distance) const {
  return Wrap(static_cast<int>(std::floor(distance / spacing_)));
}

void RacingLine::PointAt(double distance, double* x, double* y) const {
  const double at = distance / spacing_;
  const double floor = std::floor(at);
  const int i = Wrap(static_cast<int>(floor));
  const int j = Wrap(i + 1);
  const double t = at - floor;
  *x = (1 - t) * x_[i] + t * x_[j];
  *y = (1 - t) * y_[i] + t * y_[j];
}

}  // namespace remps
