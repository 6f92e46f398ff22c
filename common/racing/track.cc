#include "common/racing/track.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>

#include "common/base/data_dir.h"
#include "common/base/file_io.h"
#include "common/racing/torcs_track.h"

namespace remps {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr double kClosureDistance = 0.5;               // m
constexpr double kClosureHeading = 0.5 * kPi / 180.0;  // rad
constexpr double kMaxLength = 100'000;                 // m

// Wraps an angle into [0, 2π).
double Wrap(double angle) {
  angle = std::fmod(angle, kTwoPi);
  return angle < 0 ? angle + kTwoPi : angle;
}

// Wraps into (−π, π].
double WrapSigned(double angle) {
  angle = Wrap(angle);
  return angle > kPi ? angle - kTwoPi : angle;
}

struct Local {
  double distance_sq, along, offset, heading;
  int clamped;  // −1: before the start, +1: past the end, 0: inside
};

// The nearest point of one segment's centreline to (x, y).
Local ProjectOnSegment(const TrackSegment& s, double x, double y) {
  if (s.kind == TrackSegment::Kind::kStraight) {
    const double ux = std::cos(s.heading0), uy = std::sin(s.heading0);
    const double dx = x - s.x0, dy = y - s.y0;
    const double t = dx * ux + dy * uy;
    const double clamped = std::clamp(t, 0.0, s.length);
    const double offset = -dx * uy + dy * ux;
    const double along_error = t - clamped;
    return {along_error * along_error + offset * offset, clamped, offset,
            s.heading0, t < 0 ? -1 : (t > s.length ? 1 : 0)};
  }
  const double tau = s.turn;
  const double cx = s.x0 - tau * s.radius * std::sin(s.heading0);
  const double cy = s.y0 + tau * s.radius * std::cos(s.heading0);
  const double vx = x - cx, vy = y - cy;
  const double rho = std::hypot(vx, vy);
  const double sweep = s.length / s.radius;
  // The heading of the centreline point in the direction of v.
  const double heading = std::atan2(tau * vx, -tau * vy);
  double phi = Wrap(tau * (heading - s.heading0));
  if (phi > sweep) {
    // Outside the arc's angular range: the nearer end.
    const bool past_end = phi - sweep < kTwoPi - phi;
    phi = past_end ? sweep : 0.0;
    const double h = s.heading0 + tau * phi;
    const double px = cx + tau * s.radius * std::sin(h);
    const double py = cy - tau * s.radius * std::cos(h);
    const double ux = std::cos(h), uy = std::sin(h);
    const double dx = x - px, dy = y - py;
    const double offset = -dx * uy + dy * ux;
    return {dx * dx + dy * dy, phi * s.radius, offset, h, past_end ? 1 : -1};
  }
  const double offset = tau * (s.radius - rho);
  return {offset * offset, phi * s.radius, offset, s.heading0 + tau * phi, 0};
}

// Smallest r in (0, best) where the ray q + r·d crosses the segment's edge at
// lateral offset `edge`; `best` if none.
double RayEdge(const TrackSegment& s, double edge, double qx, double qy,
               double dx, double dy, double best) {
  constexpr double kEpsilon = 1e-9;
  if (s.kind == TrackSegment::Kind::kStraight) {
    const double ux = std::cos(s.heading0), uy = std::sin(s.heading0);
    // Edge line: a + t·u with a = p0 + edge·n, n = (−uy, ux).
    const double ax = s.x0 - edge * uy, ay = s.y0 + edge * ux;
    const double denom = dx * uy - dy * ux;  // cross(d, u)
    if (std::abs(denom) < kEpsilon) return best;
    const double wx = ax - qx, wy = ay - qy;
    const double r = (wx * uy - wy * ux) / denom;
    const double t = (wx * dy - wy * dx) / denom;
    if (r > kEpsilon && r < best && t >= 0 && t <= s.length) return r;
    return best;
  }
  const double tau = s.turn;
  const double cx = s.x0 - tau * s.radius * std::sin(s.heading0);
  const double cy = s.y0 + tau * s.radius * std::cos(s.heading0);
  const double radius = s.radius - tau * edge;
  const double wx = qx - cx, wy = qy - cy;
  const double b = dx * wx + dy * wy;
  const double c = wx * wx + wy * wy - radius * radius;
  const double discriminant = b * b - c;
  if (discriminant < 0) return best;
  const double root = std::sqrt(discriminant);
  const double sweep = s.length / s.radius;
  for (const double r : {-b - root, -b + root}) {
    if (r <= kEpsilon || r >= best) continue;
    const double px = wx + r * dx, py = wy + r * dy;
    const double heading = std::atan2(tau * px, -tau * py);
    if (Wrap(tau * (heading - s.heading0)) <= sweep) return r;
  }
  return best;
}

// The centreline pose `t` metres into segment `s`.
void PoseOnSegment(const TrackSegment& s, double t, double* x, double* y,
                   double* heading) {
  if (s.kind == TrackSegment::Kind::kStraight) {
    *x = s.x0 + t * std::cos(s.heading0);
    *y = s.y0 + t * std::sin(s.heading0);
    *heading = s.heading0;
    return;
  }
  const double cx = s.x0 - s.turn * s.radius * std::sin(s.heading0);
  const double cy = s.y0 + s.turn * s.radius * std::cos(s.heading0);
  *heading = s.heading0 + s.turn * t / s.radius;
  *x = cx + s.turn * s.radius * std::sin(*heading);
  *y = cy - s.turn * s.radius * std::cos(*heading);
}

std::unexpected<Error> LineError(std::string_view source, int line,
                                 const std::string& what) {
  return InvalidArgumentError(std::string(source) + ":" + std::to_string(line) +
                              ": " + what);
}

}  // namespace

Result<Track> Track::Parse(std::string_view text, std::string_view source) {
  Track track;
  std::istringstream in{std::string(text)};
  int line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::string keyword;
    if (!(words >> keyword)) continue;
    const auto number = [&](const char* what, double* value) -> Status {
      if (!(words >> *value) || !std::isfinite(*value) || *value <= 0) {
        return LineError(source, line_number,
                         keyword + " needs a positive " + what);
      }
      return OkStatus();
    };
    if (keyword == "name") {
      std::getline(words >> std::ws, track.name_);
      if (track.name_.empty())
        return LineError(source, line_number, "name needs a value");
      continue;
    }
    TrackSegment segment;
    if (keyword == "width") {
      REMPS_RETURN_IF_ERROR(number("width in metres", &track.width_));
    } else if (keyword == "straight") {
      REMPS_RETURN_IF_ERROR(number("length in metres", &segment.length));
      track.segments_.push_back(segment);
    } else if (keyword == "arc") {
      double degrees = 0;
      std::string direction;
      segment.kind = TrackSegment::Kind::kArc;
      REMPS_RETURN_IF_ERROR(number("radius in metres", &segment.radius));
      REMPS_RETURN_IF_ERROR(number("angle in degrees", &degrees));
      if (!(words >> direction) ||
          (direction != "left" && direction != "right")) {
        return LineError(source, line_number, "arc needs left or right");
      }
      if (degrees > 360) {
        return LineError(source, line_number,
                         "an arc turns at most 360 degrees");
      }
      segment.turn = direction == "left" ? 1 : -1;
      segment.length = segment.radius * degrees * kPi / 180.0;
      track.segments_.push_back(segment);
    } else {
      return LineError(source, line_number,
                       "unknown item '" + Printable(keyword) +
                           "' (name, width, straight, arc)");
    }
    std::string extra;
    if (words >> extra) {
      return LineError(source, line_number,
                       "unexpected '" + Printable(extra) + "'");
    }
  }
  if (track.width_ <= 0) {
    return InvalidArgumentError(std::string(source) + ": no width");
  }
  if (track.segments_.empty()) {
    return InvalidArgumentError(std::string(source) + ": no segments");
  }
  const Status closed = track.Close();
  if (!closed)
    return std::unexpected(closed.error().WithContext(std::string(source)));
  return track;
}

Status Track::Close() {
  double x = 0, y = 0, heading = 0, distance = 0;
  for (size_t i = 0; i < segments_.size(); ++i) {
    TrackSegment& s = segments_[i];
    if (s.kind == TrackSegment::Kind::kArc && s.radius <= width_ / 2) {
      return InvalidArgumentError(
          "segment " + std::to_string(i + 1) +
          ": an arc's radius must exceed half the width");
    }
    s.x0 = x;
    s.y0 = y;
    s.heading0 = heading;
    s.start = distance;
    if (s.kind == TrackSegment::Kind::kStraight) {
      x += s.length * std::cos(heading);
      y += s.length * std::sin(heading);
    } else {
      const double cx = x - s.turn * s.radius * std::sin(heading);
      const double cy = y + s.turn * s.radius * std::cos(heading);
      heading += s.turn * s.length / s.radius;
      x = cx + s.turn * s.radius * std::sin(heading);
      y = cy - s.turn * s.radius * std::cos(heading);
    }
    distance += s.length;
  }
  for (TrackSegment& s : segments_) {
    // Centred on the middle of the centreline; the farthest centreline point
    // is an end: half the length for a straight, the half-sweep chord for an
    // arc.
    double heading = 0;
    PoseOnSegment(s, s.length / 2, &s.bound_x, &s.bound_y, &heading);
    const double reach =
        s.kind == TrackSegment::Kind::kStraight
            ? s.length / 2
            : 2 * s.radius *
                  std::sin(std::min(s.length / s.radius / 4, kPi / 2));
    s.bound_radius = reach + width_ / 2 + 1e-6;
  }
  if (distance > kMaxLength) {
    return OutOfRangeError("a track is at most 100 km long");
  }
  const double gap = std::hypot(x, y);
  const double turn = std::abs(WrapSigned(heading));
  if (gap > kClosureDistance || turn > kClosureHeading) {
    return InvalidArgumentError(
        "the segments do not close the loop: they end " + std::to_string(gap) +
        " m and " + std::to_string(turn * 180 / kPi) +
        " degrees away from the start");
  }
  length_ = distance;
  return OkStatus();
}

Result<Track> Track::Load(const std::filesystem::path& path) {
  REMPS_ASSIGN_OR_RETURN(const std::string text,
                         ReadRegularFile(path, 16u << 20, "track"));
  return Parse(text, path.string());
}

int Track::SegmentIndexAt(double distance) const {
  const auto it = std::upper_bound(
      segments_.begin(), segments_.end(), distance,
      [](double d, const TrackSegment& s) { return d < s.start; });
  return std::max(0, static_cast<int>(it - segments_.begin()) - 1);
}

void Track::PoseAt(double distance, double* x, double* y,
                   double* heading) const {
  distance = std::fmod(distance, length_);
  if (distance < 0) distance += length_;
  const TrackSegment& s = segments_[SegmentIndexAt(distance)];
  PoseOnSegment(s, distance - s.start, x, y, heading);
}

const TrackSegment& Track::SegmentAt(double distance) const {
  distance = std::fmod(distance, length_);
  if (distance < 0) distance += length_;
  return segments_[SegmentIndexAt(distance)];
}

TrackPoint Track::Project(double x, double y, int hint) const {
  const int n = static_cast<int>(segments_.size());
  hint = ((hint % n) + n) % n;
  // The hinted segment and its neighbours first: a car moves by metres per
  // step, so the answer is almost always among them.
  int best_segment = -1;
  Local best{std::numeric_limits<double>::infinity(), 0, 0, 0};
  const auto consider = [&](int i) {
    const Local local = ProjectOnSegment(segments_[i], x, y);
    if (local.distance_sq < best.distance_sq) {
      best = local;
      best_segment = i;
    }
  };
  consider(hint);
  // A point beyond a segment's end belongs to the next one (or further): walk
  // on while the nearest point is an end and the next segment is nearer.
  for (int steps = 0; steps < n && best.clamped != 0; ++steps) {
    const int before = best_segment;
    consider((best_segment + best.clamped + n) % n);
    if (best_segment == before) break;
  }
  // Off the track's reach of the hint (a teleport, a reset): everything.
  if (best.clamped != 0 || best.distance_sq > width_ * width_) {
    for (int i = 0; i < n; ++i) consider(i);
  }
  const TrackSegment& s = segments_[best_segment];
  double distance = s.start + best.along;
  if (distance >= length_) distance -= length_;
  return {distance, best.offset, best.heading, best_segment};
}

double Track::RayToEdge(double x, double y, double angle, double max_range,
                        const TrackPoint& point) const {
  double out = 0;
  RaysToEdge(x, y, {&angle, 1}, max_range, point, {&out, 1});
  return out;
}

void Track::RaysToEdge(double x, double y, std::span<const double> angles,
                       double max_range, const TrackPoint& point,
                       std::span<double> out) const {
  // The segments within reach along the track, nearest first: the one the
  // point is on, then alternately ahead and behind.
  const int n = static_cast<int>(segments_.size());
  const double reach = max_range + width_;
  std::array<int, 64> candidates;
  int count = 0;
  candidates[count++] = point.segment;
  const TrackSegment& here = segments_[point.segment];
  double ahead = here.start + here.length - point.distance;
  double behind = point.distance - here.start;
  int forward = 1, backward = 1;
  while (count < static_cast<int>(candidates.size()) &&
         (ahead < reach || behind < reach) && forward + backward <= n) {
    if (ahead < reach) {
      const int i = (point.segment + forward++) % n;
      candidates[count++] = i;
      ahead += segments_[i].length;
    }
    if (behind < reach && count < static_cast<int>(candidates.size()) &&
        forward + backward <= n) {
      const int i = (point.segment - backward++ + n) % n;
      candidates[count++] = i;
      behind += segments_[i].length;
    }
  }
  const bool complete = ahead >= reach && behind >= reach;
  for (size_t r = 0; r < angles.size(); ++r) {
    const double dx = std::cos(angles[r]), dy = std::sin(angles[r]);
    double best = max_range;
    const auto test = [&](const TrackSegment& s) {
      // Reject segments the ray cannot reach before `best`.
      const double wx = s.bound_x - x, wy = s.bound_y - y;
      const double along = wx * dx + wy * dy;
      if (along < -s.bound_radius || along - s.bound_radius > best) return;
      const double across = wx * dy - wy * dx;
      if (std::abs(across) > s.bound_radius) return;
      best = RayEdge(s, width_ / 2, x, y, dx, dy, best);
      best = RayEdge(s, -width_ / 2, x, y, dx, dy, best);
    };
    for (int k = 0; k < count; ++k) test(segments_[candidates[k]]);
    // A track of more segments in reach than the list holds: the rest too.
    if (!complete) {
      for (int i = 0; i < n; ++i) test(segments_[i]);
    }
    out[r] = best;
  }
}

}  // namespace remps

namespace remps {

Result<Track> ShippedTrack(const std::string& name) {
  if (name != "fast" && name != "technical") {
    return NotFoundError("no shipped track '" + name +
                         "' (fast, technical; or give a track file)");
  }
  return Track::Load(DataDir() / "tracks" / (name + ".txt"));
}

bool NamesTrackFile(const std::string& name_or_path) {
  return name_or_path.find('/') != std::string::npos ||
         name_or_path.find('.') != std::string::npos;
}

Result<Track> LoadTrack(const std::string& name_or_path) {
  if (name_or_path.starts_with("torcs:")) {
    return LoadTorcsTrack(InstalledTorcsTrack(name_or_path.substr(6)));
  }
  if (name_or_path.ends_with(".xml")) return LoadTorcsTrack(name_or_path);
  return NamesTrackFile(name_or_path) ? Track::Load(name_or_path)
                                      : ShippedTrack(name_or_path);
}

}  // namespace remps
