// RUN_DIR/configurations.csv: every decision of the configurator, one row
// "version,outcome,omega,reason" (ω as space-separated numbers at full
// precision), appended and flushed as it is made. On restart the configurator
// reloads the last applied row, so that the configuration in force survives
// it. A torn or malformed row (a crash mid-write) is skipped on reading.

#ifndef REMPS_CONFIGURATOR_CONFIGURATION_HISTORY_H_
#define REMPS_CONFIGURATOR_CONFIGURATION_HISTORY_H_

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "common/base/status.h"
#include "common/transport/messages.h"

namespace remps {

class ConfigurationHistory {
 public:
  // Opens (creating the directory and the header if needed) `path` for
  // appending.
  static Result<ConfigurationHistory> Open(const std::filesystem::path& path);

  // The last decision that applied a configuration (applied or clipped), as
  // read at Open(); `run_id` is set to the caller's.
  const std::optional<ConfigurationMessage>& last_applied() const {
    return last_applied_;
  }

  Status Append(const ConfigurationMessage& decision);

  const std::filesystem::path& path() const { return path_; }

 private:
  ConfigurationHistory(std::filesystem::path path, std::ofstream out,
                       std::optional<ConfigurationMessage> last_applied)
      : path_(std::move(path)),
        out_(std::move(out)),
        last_applied_(std::move(last_applied)) {}

  std::filesystem::path path_;
  std::ofstream out_;
  std::optional<ConfigurationMessage> last_applied_;
};

// One row of the file, or nothing if it does not parse (exposed for tests).
std::optional<ConfigurationMessage> ParseHistoryRow(const std::string& line);

}  // namespace remps

#endif  // REMPS_CONFIGURATOR_CONFIGURATION_HISTORY_H_
