#include "common/environments/scr/scr_environment_registration.h"

#include "common/environment_registry/environment_registry.h"

namespace remps {

ScrOptions ToScrOptions(const config::ScrConfig& scr) {
  ScrOptions options;
  if (!scr.host().empty()) options.host = scr.host();
  if (scr.has_port()) options.port = static_cast<uint16_t>(scr.port());
  if (scr.has_timeout_ms())
    options.timeout = std::chrono::milliseconds(scr.timeout_ms());
  if (scr.has_max_steps())
    options.max_steps = static_cast<int>(scr.max_steps());
  if (!scr.client_id().empty()) options.client_id = scr.client_id();
  return options;
}

namespace {

Status ValidateScr(const EnvironmentArguments& args) {
  const auto& scr = args.config.scr();
  if (scr.has_port() && (scr.port() == 0 || scr.port() > 65535)) {
    return OutOfRangeError("environment.scr.port must be in [1, 65535]");
  }
  if (scr.has_timeout_ms() &&
      (scr.timeout_ms() == 0 || scr.timeout_ms() > 60'000)) {
    return OutOfRangeError("environment.scr.timeout_ms must be in [1, 60000]");
  }
  if (scr.has_max_steps() &&
      (scr.max_steps() == 0 || scr.max_steps() > 1'000'000)) {
    return OutOfRangeError("environment.scr.max_steps must be in [1, 1000000]");
  }
  return OkStatus();
}

Result<std::unique_ptr<ConfMdp>> MakeScr(const EnvironmentArguments& args) {
  REMPS_ASSIGN_OR_RETURN(
      auto made, ScrEnvironment::Create(ToScrOptions(args.config.scr())));
  return std::unique_ptr<ConfMdp>(std::move(made));
}

REMPS_REGISTER_ENVIRONMENT((EnvironmentRegistration{
    .name = "scr",
    .summary = "the racing task driven in a TORCS-compatible SCR server",
    .validate = ValidateScr,
    .make = MakeScr}));

}  // namespace
}  // namespace remps
