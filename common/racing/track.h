// Race tracks for the car-setup driving task (thesis §5.3, spec §5): closed
// sequences of straights and circular arcs of one width, loaded from a small
// text format, with the geometry a driving environment needs computed
// analytically — the Frenet projection of a point (distance along the
// centreline, signed offset from it, the centreline's heading there) and the
// distance along a ray to the nearest track edge (TORCS's range finders).
//
// Text format, one item per line, '#' starts a comment:
//   name <text>
//   width <metres>
//   straight <length m>
//   arc <radius m> <angle degrees> left|right
// The track starts at the origin heading along +x; the segments must close the
// loop (end within 0.5 m and 0.5° of the start), and the radius of every arc
// must exceed half the width.
//
// Const methods; a Track may be shared by threads.

#ifndef REMPS_COMMON_RACING_TRACK_H_
#define REMPS_COMMON_RACING_TRACK_H_

#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "common/base/status.h"

namespace remps {

struct TrackSegment {
  enum class Kind { kStraight, kArc };
  Kind kind = Kind::kStraight;
  double length = 0;  // along the centreline, m
  double radius = 0;  // arcs only
  int turn = 0;       // arcs: +1 left (counter-clockwise), −1 right
  // Start pose on the centreline and the distance from the start line.
  double x0 = 0, y0 = 0, heading0 = 0, start = 0;
  // A circle that holds the segment's whole road (both edges), for cheap
  // rejection of rays that cannot reach it.
  double bound_x = 0, bound_y = 0, bound_radius = 0;
};

// A point relative to the track.
struct TrackPoint {
  double distance = 0;  // along the centreline from the start line, [0, length)
  double offset = 0;    // signed distance from the centreline, + to the left
  double heading = 0;   // of the centreline at `distance`, radians
  int segment = 0;
};

class Track {
 public:
  // Errors name the source, the line and what is wrong.
  static Result<Track> Parse(std::string_view text, std::string_view source);
  static Result<Track> Load(const std::filesystem::path& path);

  const std::string& name() const { return name_; }
  double width() const { return width_; }
  double length() const { return length_; }
  const std::vector<TrackSegment>& segments() const { return segments_; }

  // The nearest centreline point of (x, y). `hint`: a segment near the point
  // (the last result's), searched first; any value is correct, a good one is
  // fast.
  TrackPoint Project(double x, double y, int hint = 0) const;

  // Distance from (x, y) along direction `angle` (radians, world frame) to the
  // first track edge, capped at `max_range`. Only the edges of segments within
  // max_range (plus the width) of `point` along the track are considered, so
  // the point must be on the track for the result to be the true distance.
  double RayToEdge(double x, double y, double angle, double max_range,
                   const TrackPoint& point) const;

  // RayToEdge() for several rays from one point at once (angles in the world
  // frame), sharing the search for nearby segments: what a car's range finders
  // need every step. Precondition: out.size() == angles.size().
  void RaysToEdge(double x, double y, std::span<const double> angles,
                  double max_range, const TrackPoint& point,
                  std::span<double> out) const;

  // The segment that holds `distance` (wrapped into [0, length)).
  const TrackSegment& SegmentAt(double distance) const;

  // The centreline pose at `distance` (wrapped into [0, length)).
  void PoseAt(double distance, double* x, double* y, double* heading) const;

 private:
  Track() = default;
  Status Close();  // lays out the segments and checks the loop
  int SegmentIndexAt(double distance) const;  // distance in [0, length)

  std::string name_ = "track";
  double width_ = 0, length_ = 0;
  std::vector<TrackSegment> segments_;
};

// The tracks shipped in deploy/tracks/ ("fast", "technical"), by name.
Result<Track> ShippedTrack(const std::string& name);

// Whether `name_or_path` names a track file rather than a shipped track: it
// has a directory or an extension.
bool NamesTrackFile(const std::string& name_or_path);

// A shipped track by name, a track file (NamesTrackFile()), a TORCS track
// file (ending in .xml) or an installed TORCS track ("torcs:NAME",
// common/racing/torcs_track.h).
Result<Track> LoadTrack(const std::string& name_or_path);

}  // namespace remps

#endif  // REMPS_COMMON_RACING_TRACK_H_
