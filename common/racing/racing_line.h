// A racing line for a track: the path within the road, a margin from each
// edge, that bends as little as possible, as a racing driver (or TORCS's
// robot berniw) takes it: out wide before a corner, to the apex, out wide
// again. It lets the reference driver corner at the speeds the car's grip
// allows on the line actually driven rather than on the centreline, whose
// corners are tighter.
//
// The line is a lateral offset from the centreline every `spacing` metres of
// centreline distance. It minimises the sum of squared second differences of
// its points (a discrete curvature) by exact coordinate descent, each offset
// clamped to the road, from coarse samples to fine ones so that the long
// bends converge as fast as the short ones.
//
// Immutable once planned; may be shared by threads.

#ifndef REMPS_COMMON_RACING_RACING_LINE_H_
#define REMPS_COMMON_RACING_RACING_LINE_H_

#include <vector>

#include "common/base/status.h"
#include "common/racing/track.h"

namespace remps {

class RacingLine {
 public:
  // `margin`: the closest the line comes to an edge, m; the road less both
  // margins must be wider than 0. `spacing`: m of centreline between points.
  static Result<RacingLine> Plan(const Track& track, double margin = 1.5,
                                 double spacing = 2.0);

  // Samples of the line, point i at centreline distance i·spacing().
  int size() const { return static_cast<int>(offset_.size()); }
  double spacing() const { return spacing_; }
  double offset(int i) const { return offset_[Wrap(i)]; }
  double x(int i) const { return x_[Wrap(i)]; }
  double y(int i) const { return y_[Wrap(i)]; }
  // Signed curvature of the line at point i, 1/m (+: turning left).
  double curvature(int i) const { return curvature_[Wrap(i)]; }
  // Length of the line from point i to point i + 1, m.
  double step_length(int i) const { return step_length_[Wrap(i)]; }
  // Total length of the line, m (shorter than the centreline's on most
  // tracks).
  double length() const { return length_; }

  // The line's point at centreline distance `distance` (any value; wrapped),
  // interpolated linearly between samples.
  void PointAt(double distance, double* x, double* y) const;
  // The sample at or before centreline distance `distance` (wrapped).
  int IndexAt(double distance) const;

 private:
  RacingLine() = default;
  int Wrap(int i) const {
    const int n = size();
    return ((i % n) + n) % n;
  }

  double spacing_ = 0, length_ = 0;
  std::vector<double> offset_, x_, y_, curvature_, step_length_;
};

}  // namespace remps

#endif  // REMPS_COMMON_RACING_RACING_LINE_H_
