// The queue's one registration: its name, its parameters (checked by the
// registry against these declarations before Make sees them) and how to make
// it. Nothing else in the tree names the queue.

#include "common/environment_registry/environment_registry.h"
#include "common/environments/queue/queue_cmdp.h"

namespace remps {
namespace {

Result<std::unique_ptr<ConfMdp>> MakeQueue(const EnvironmentArguments& args) {
  QueueParams params{.arrival_rate = args.param("arrival_rate"),
                     .capacity = args.param("capacity"),
                     .admission_reward = args.param("admission_reward"),
                     .holding_cost = args.param("holding_cost"),
                     .service_noise_std = args.param("service_noise_std"),
                     .episode_length = args.int_param("episode_length"),
                     .min_service_rate = args.param("min_service_rate"),
                     .max_service_rate = args.param("max_service_rate")};
  REMPS_ASSIGN_OR_RETURN(auto made, QueueCmdp::Create(params));
  return std::unique_ptr<ConfMdp>(std::move(made));
}

Status ValidateQueue(const EnvironmentArguments& args) {
  if (!(args.param("min_service_rate") < args.param("max_service_rate"))) {
    return InvalidArgumentError(
        "environment.registered.params: min_service_rate must be below "
        "max_service_rate");
  }
  return OkStatus();
}

REMPS_REGISTER_ENVIRONMENT((EnvironmentRegistration{
    .name = "queue",
    .summary = "a service queue whose service rate ω is configured (the worked "
               "example)",
    .parameters = {{.name = "arrival_rate",
                    .default_value = 1.0,
                    .low = 0,
                    .high = 100,
                    .meaning = "work arriving per step"},
                   {.name = "capacity",
                    .default_value = 20,
                    .low = 1e-3,
                    .high = 1e6,
                    .meaning = "the most work the queue holds"},
                   {.name = "admission_reward",
                    .default_value = 1.0,
                    .low = 0,
                    .high = 1e6,
                    .meaning = "reward for admitting a step's work"},
                   {.name = "holding_cost",
                    .default_value = 0.1,
                    .low = 0,
                    .high = 1e6,
                    .meaning = "cost per step and unit of work waiting"},
                   {.name = "service_noise_std",
                    .default_value = 0.1,
                    .low = 0,
                    .high = 100,
                    .meaning = "noise of the work served per step"},
                   {.name = "episode_length",
                    .default_value = 100,
                    .low = 1,
                    .high = 1e6,
                    .integer = true,
                    .meaning = "steps per episode"},
                   {.name = "min_service_rate",
                    .default_value = 0.2,
                    .low = 1e-6,
                    .high = 1e6,
                    .meaning = "ω's lower bound"},
                   {.name = "max_service_rate",
                    .default_value = 1.5,
                    .low = 1e-6,
                    .high = 1e6,
                    .meaning = "ω's upper bound"}},
    .validate = ValidateQueue,
    .make = MakeQueue}));

}  // namespace
}  // namespace remps
