#include "common/base/logging.h"

#include <spdlog/sinks/stdout_color_sinks.h>

namespace remps {

Status InitLogging(const std::string& process_name, const std::string& level) {
  const spdlog::level::level_enum parsed = spdlog::level::from_str(level);
  if (parsed == spdlog::level::off && level != "off") {
    return InvalidArgumentError("unknown log level '" + level +
                                "' (use trace, debug, info, warn, error, off)");
  }
  auto logger = spdlog::stderr_color_mt(process_name);
  logger->set_pattern("[%H:%M:%S.%e] [%n] [%^%l%$] %v");
  logger->set_level(parsed);
  spdlog::set_default_logger(logger);
  return OkStatus();
}

}  // namespace remps
