#include "common/racing/racing_cmdp.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace remps {
namespace {

constexpr double kDegree = std::numbers::pi / 180;
constexpr double kKmh = 3.6;
constexpr double kStepSeconds = 0.02;
constexpr double kMaxRange = 200;
constexpr double kPenalty = -1000;
constexpr int kProgressGraceSteps = 200;
constexpr double kMinProgressKmh = 5;

double Map(std::span<const double> omega, const SetupRanges& ranges, int k) {
  return ranges[k][0] + omega[k] * (ranges[k][1] - ranges[k][0]);
}

double WrapSigned(double angle) {
  return std::remainder(angle, 2 * std::numbers::pi);
}

}  // namespace

Status RacingParams::Validate() const {
  if (max_steps < 1 || max_steps > 1'000'000) {
    return OutOfRangeError("racing: max_steps must be in [1, 1000000]");
  }
  if (!(start_offset_std >= 0) || !(start_heading_std >= 0) ||
      !std::isfinite(start_offset_std) || !std::isfinite(start_heading_std)) {
    return OutOfRangeError("racing: start noise must be finite and >= 0");
  }
  return OkStatus();
}

VehicleSetup SetupFromConfiguration(std::span<const double> omega,
                                    const SetupRanges& ranges) {
  return {.rear_wing_deg = Map(omega, ranges, 0),
          .front_wing_deg = Map(omega, ranges, 1),
          .brake_front_share = Map(omega, ranges, 2),
          .front_antiroll = Map(omega, ranges, 3),
          .rear_antiroll = Map(omega, ranges, 4),
          .front_disk_m = Map(omega, ranges, 5),
          .rear_disk_m = Map(omega, ranges, 6)};
}

StepOutcome RacingOutcome(std::span<const double> observation, int steps,
                          int max_steps) {
  const double angle = observation[0];
  const double speed_x = observation[2];
  const double track_pos = observation[kTrackPosIndex];
  const bool off_track = std::abs(track_pos) > 1;
  const bool backward = std::cos(angle) < 0;
  const bool stalled = steps > kProgressGraceSteps && speed_x < kMinProgressKmh;
  if (off_track || backward || stalled) {
    return {.reward = kPenalty, .kind = StepKind::kTerminal};
  }
  return {
      .reward = speed_x * std::cos(angle),
      .kind = steps >= max_steps ? StepKind::kTimeLimit : StepKind::kRunning};
}

EnvSpec RacingSpec(int max_steps) {
  return EnvSpec{
      .name = "racing",
      .observation_space =
          Space::Box(std::vector<double>(kRacingStateDim, -1e9),
                     std::vector<double>(kRacingStateDim, 1e9)),
      .action_space = Space::Box({-1, -1}, {1, 1}),
      .configuration_space =
          {.names = {"rear_wing", "front_wing", "brake_repartition",
                     "front_antiroll_bar", "rear_antiroll_bar",
                     "front_brake_disk", "rear_brake_disk"},
           .low = std::vector<double>(kRacingSetupDim, 0.0),
           .high = std::vector<double>(kRacingSetupDim, 1.0),
           .default_value = std::vector<double>(kRacingSetupDim, 0.5),
           .units =
               std::vector<std::string>(kRacingSetupDim, "share of its range")},
      .max_episode_steps = max_steps};
}

RacingCmdp::RacingCmdp(std::shared_ptr<const Track> track,
                       const RacingParams& params)
    : track_(std::move(track)),
      params_(params),
      spec_(RacingSpec(params.max_steps)),
      vehicle_(params.car, {}) {
  omega_.fill(0.5);
  vehicle_.set_setup(SetupFromConfiguration(omega_, params_.ranges));
}

Result<std::unique_ptr<RacingCmdp>> RacingCmdp::Create(
    std::shared_ptr<const Track> track, const RacingParams& params) {
  if (!track) return InvalidArgumentError("racing: no track");
  REMPS_RETURN_IF_ERROR(params.Validate());
  return std::unique_ptr<RacingCmdp>(new RacingCmdp(std::move(track), params));
}

Status RacingCmdp::Configure(std::span<const double> omega) {
  REMPS_RETURN_IF_ERROR(spec_.configuration_space.Validate(omega));
  std::copy(omega.begin(), omega.end(), omega_.begin());
  vehicle_.set_setup(SetupFromConfiguration(omega_, params_.ranges));
  return OkStatus();
}

std::unique_ptr<ConfMdp> RacingCmdp::Clone() const {
  return std::unique_ptr<ConfMdp>(new RacingCmdp(*this));
}

void RacingCmdp::Reset(Rng& rng, std::span<double> observation) {
  double x, y, heading;
  track_->PoseAt(0, &x, &y, &heading);
  const double offset = params_.start_offset_std * rng.Normal();
  x -= offset * std::sin(heading);
  y += offset * std::cos(heading);
  vehicle_.Reset(x, y, heading + params_.start_heading_std * rng.Normal(), 0);
  point_ = track_->Project(x, y, 0);
  progress_ = 0;
  steps_ = 0;
  running_ = true;
  Observe(observation);
}

StepOutcome RacingCmdp::Step(std::span<const double> action, Rng&,
                             std::span<double> observation) {
  const double pedal = std::clamp(action[0], -1.0, 1.0);
  const double steer = std::clamp(action[1], -1.0, 1.0);
  vehicle_.Advance(pedal, steer, kStepSeconds);
  const VehicleState& s = vehicle_.state();
  const double before = point_.distance;
  point_ = track_->Project(s.x, s.y, point_.segment);
  progress_ += std::remainder(point_.distance - before, track_->length());
  ++steps_;
  Observe(observation);

  const StepOutcome outcome =
      RacingOutcome(observation, steps_, params_.max_steps);
  running_ = outcome.kind == StepKind::kRunning;
  return outcome;
}

void RacingCmdp::Observe(std::span<double> o) {
  const VehicleState& s = vehicle_.state();
  // TORCS: the track axis direction minus the car direction.
  o[0] = WrapSigned(point_.heading - s.yaw);
  o[1] = s.rpm;
  o[2] = s.vx * kKmh;
  o[3] = s.vy * kKmh;
  o[4] = 0;
  const bool on_track = std::abs(point_.offset) <= track_->width() / 2;
  if (on_track) {
    std::array<double, kRangeFinders> angles;
    for (int k = 0; k < kRangeFinders; ++k)
      angles[k] = s.yaw + kRangeFinderAngles[k] * kDegree;
    track_->RaysToEdge(s.x, s.y, angles, kMaxRange, point_,
                       o.subspan(kTrackIndex, kRangeFinders));
  } else {
    // TORCS returns −1 for every range finder while the car is off the track.
    std::fill_n(o.begin() + kTrackIndex, kRangeFinders, -1.0);
  }
  o[kTrackPosIndex] = point_.offset / (track_->width() / 2);
  for (int i = 0; i < 4; ++i) o[kTrackPosIndex + 1 + i] = s.wheel_speed[i];
}

}  // namespace remps
