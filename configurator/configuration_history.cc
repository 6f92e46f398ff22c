#include "configurator/configuration_history.h"

#include <iomanip>
#include <sstream>

#include "common/base/number_list.h"

namespace remps {
namespace {

constexpr char kHeader[] = "version,outcome,omega,reason";

std::optional<ConfigurationMessage::Outcome> OutcomeNamed(
    std::string_view name) {
  for (const auto outcome : {ConfigurationMessage::Outcome::kApplied,
                             ConfigurationMessage::Outcome::kClipped,
                             ConfigurationMessage::Outcome::kRejected}) {
    if (OutcomeName(outcome) == name) return outcome;
  }
  return std::nullopt;
}

}  // namespace

std::optional<ConfigurationMessage> ParseHistoryRow(const std::string& line) {
  std::stringstream row(line);
  std::string version, outcome, omega, reason;
  if (!std::getline(row, version, ',') || !std::getline(row, outcome, ',') ||
      !std::getline(row, omega, ','))
    return std::nullopt;
  std::getline(row, reason);
  const auto parsed_version = ParseUnsigned(version);
  const auto parsed_outcome = OutcomeNamed(outcome);
  const auto parsed_omega = ParseNumberList(omega, ' ');
  if (!parsed_version || !parsed_outcome || !parsed_omega) return std::nullopt;
  return ConfigurationMessage{.version = *parsed_version,
                              .omega = *parsed_omega,
                              .outcome = *parsed_outcome,
                              .reason = reason};
}

Result<ConfigurationHistory> ConfigurationHistory::Open(
    const std::filesystem::path& path) {
  std::error_code error;
  std::filesystem::create_directories(path.parent_path(), error);
  std::optional<ConfigurationMessage> last;
  bool has_header = false;
  {
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);) {
      has_header |= line == kHeader;
      const auto decision = ParseHistoryRow(line);
      if (decision &&
          decision->outcome != ConfigurationMessage::Outcome::kRejected)
        last = decision;
    }
  }
  std::ofstream out(path, std::ios::app);
  if (!out) return IoError("cannot open '" + path.string() + "' to append");
  if (!has_header) out << kHeader << "\n" << std::flush;
  return ConfigurationHistory(path, std::move(out), std::move(last));
}

Status ConfigurationHistory::Append(const ConfigurationMessage& decision) {
  std::ostringstream omega;
  for (size_t i = 0; i < decision.omega.size(); ++i)
    omega << (i ? " " : "") << std::setprecision(17) << decision.omega[i];
  out_ << decision.version << "," << OutcomeName(decision.outcome) << ","
       << omega.str() << "," << decision.reason << "\n"
       << std::flush;
  if (!out_) return IoError("cannot append to '" + path_.string() + "'");
  return OkStatus();
}

}  // namespace remps
