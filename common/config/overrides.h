// Command-line overrides of config fields: `--set field.path=value`, where the
// path is the text-format field path from the root message (e.g.
// `algorithm.remps.epsilon=0.01`, `seed=7`, `environment.initial_omega=0.5`).
// Intermediate messages are created (which selects a oneof branch); a repeated
// field takes a comma-separated list that replaces its contents; a map's entry
// is named by its key as the path's last part
// (`environment.registered.params.step_wait_ms=10`, added or replaced); enum
// values are given by name. Errors name the path and the value.

#ifndef REMPS_COMMON_CONFIG_OVERRIDES_H_
#define REMPS_COMMON_CONFIG_OVERRIDES_H_

#include <google/protobuf/message.h>

#include <string_view>

#include "common/base/status.h"

namespace remps {

// Applies one "path=value" override to `message`. On error the message may hold
// the intermediate messages created along the path but no changed value.
Status ApplyOverride(std::string_view assignment,
                     google::protobuf::Message& message);

}  // namespace remps

#endif  // REMPS_COMMON_CONFIG_OVERRIDES_H_
