// The latency environment's one registration (latency_cmdp.h): its name, its
// declared parameters, how to make it and its exact model.

#include "common/environment_registry/environment_registry.h"
#include "common/environments/latency/latency_cmdp.h"

namespace remps {
namespace {

LatencyParams ParamsOf(const EnvironmentArguments& args) {
  return {.step_wait_ms = args.param("step_wait_ms"),
          .step_cpu_ms = args.param("step_cpu_ms"),
          .noise_std = args.param("noise_std"),
          .start_std = args.param("start_std"),
          .episode_length = args.int_param("episode_length"),
          .min_gain = args.param("min_gain"),
          .max_gain = args.param("max_gain"),
          .initial_gain = args.param("initial_gain")};
}

Result<std::unique_ptr<ConfMdp>> MakeLatency(const EnvironmentArguments& args) {
  REMPS_ASSIGN_OR_RETURN(auto made, LatencyCmdp::Create(ParamsOf(args)));
  return std::unique_ptr<ConfMdp>(std::move(made));
}

Result<std::unique_ptr<TransitionModel>> MakeLatencyModel(
    const EnvironmentArguments& args) {
  REMPS_ASSIGN_OR_RETURN(auto made,
                         LatencyTransitionModel::Create(ParamsOf(args)));
  return std::unique_ptr<TransitionModel>(std::move(made));
}

Status ValidateLatency(const EnvironmentArguments& args) {
  const Status valid = ParamsOf(args).Validate();
  if (valid) return valid;
  return InvalidArgumentError("environment.registered.params: " +
                              valid.error().message());
}

REMPS_REGISTER_ENVIRONMENT((EnvironmentRegistration{
    .name = "latency",
    .summary = "a step that waits (a remote simulator's stand-in) over a "
               "pursuit whose actuator gain ω is configured; for scale runs",
    .parameters = {{.name = "step_wait_ms",
                    .default_value = 1.0,
                    .low = 0,
                    .high = 60'000,
                    .meaning = "milliseconds each step waits"},
                   {.name = "step_cpu_ms",
                    .default_value = 0.0,
                    .low = 0,
                    .high = 60'000,
                    .meaning = "milliseconds each step computes (busy loop)"},
                   {.name = "noise_std",
                    .default_value = 0.1,
                    .low = 1e-6,
                    .high = 100,
                    .meaning = "standard deviation of the step's noise"},
                   {.name = "start_std",
                    .default_value = 1.0,
                    .low = 0,
                    .high = 100,
                    .meaning = "standard deviation of the start state"},
                   {.name = "episode_length",
                    .default_value = 50,
                    .low = 1,
                    .high = 1e6,
                    .integer = true,
                    .meaning = "steps per episode"},
                   {.name = "min_gain",
                    .default_value = 0.05,
                    .low = 1e-6,
                    .high = 100,
                    .meaning = "ω's lower bound"},
                   {.name = "max_gain",
                    .default_value = 1.0,
                    .low = 1e-6,
                    .high = 100,
                    .meaning = "ω's upper bound"},
                   {.name = "initial_gain",
                    .default_value = 0.2,
                    .low = 1e-6,
                    .high = 100,
                    .meaning = "ω's default"}},
    .validate = ValidateLatency,
    .make = MakeLatency,
    .make_exact_model = MakeLatencyModel}));

}  // namespace
}  // namespace remps
