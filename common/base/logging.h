// The logging seam: all of remps logs through spdlog's default logger,
// configured once per process here, so that a process's name and the verbosity
// are set in one place.

#ifndef REMPS_COMMON_BASE_LOGGING_H_
#define REMPS_COMMON_BASE_LOGGING_H_

#include <spdlog/spdlog.h>

#include <string>

#include "common/base/status.h"

namespace remps {

// Names the process in every line ("[remps-learner] ...") and sets the level
// from `level` ("trace", "debug", "info", "warn", "error", "off").
Status InitLogging(const std::string& process_name, const std::string& level);

}  // namespace remps

#endif  // REMPS_COMMON_BASE_LOGGING_H_
