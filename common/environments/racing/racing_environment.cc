// The racing task's registration ("racing", config `environment { racing {
// ... } }`). It has no exact model: REMPS on it needs a learned one.

#include <cmath>

#include "common/environment_registry/environment_registry.h"
#include "common/racing/racing_cmdp.h"

namespace remps {
namespace {

Status ValidateRacing(const EnvironmentArguments& args) {
  const auto& racing = args.config.racing();
  if (racing.has_max_steps() &&
      (racing.max_steps() == 0 || racing.max_steps() > 1'000'000)) {
    return OutOfRangeError(
        "environment.racing.max_steps must be in [1, 1000000]");
  }
  if (racing.has_start_offset_std()) {
    REMPS_RETURN_IF_ERROR(RequireFiniteNonNegative(
        racing.start_offset_std(), "environment.racing.start_offset_std"));
  }
  if (racing.has_start_heading_std()) {
    REMPS_RETURN_IF_ERROR(RequireFiniteNonNegative(
        racing.start_heading_std(), "environment.racing.start_heading_std"));
  }
  return OkStatus();
}

Result<std::unique_ptr<ConfMdp>> MakeRacing(const EnvironmentArguments& args) {
  const auto& racing = args.config.racing();
  const std::string name =
      racing.track().empty() ? "technical" : racing.track();
  Result<Track> track = LoadTrack(name);
  if (!track) {
    return std::unexpected(
        track.error().WithContext("environment.racing.track"));
  }
  RacingParams params;
  if (racing.has_max_steps())
    params.max_steps = static_cast<int>(racing.max_steps());
  if (racing.has_start_offset_std())
    params.start_offset_std = racing.start_offset_std();
  if (racing.has_start_heading_std())
    params.start_heading_std = racing.start_heading_std();
  REMPS_ASSIGN_OR_RETURN(
      auto made, RacingCmdp::Create(
                     std::make_shared<const Track>(std::move(*track)), params));
  return std::unique_ptr<ConfMdp>(std::move(made));
}

REMPS_REGISTER_ENVIRONMENT((EnvironmentRegistration{
    .name = "racing",
    .summary = "a car on a track whose 7-parameter setup is configured (§5.3)",
    .validate = ValidateRacing,
    .make = MakeRacing}));

}  // namespace
}  // namespace remps
