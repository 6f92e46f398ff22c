#include "configurator/approval_box.h"

#include <fstream>
#include <iomanip>
#include <sstream>

#include "common/base/file_io.h"

namespace remps {
namespace {

constexpr char kPending[] = "pending_configuration.txt";
constexpr char kApprovals[] = "approvals.txt";

}  // namespace

Status ApprovalBox::Request(const ConfigurationMessage& decision) const {
  std::ostringstream text;
  text << "version " << decision.version << "\nomega";
  for (double w : decision.omega) text << " " << std::setprecision(17) << w;
  text << "\nreason " << decision.reason << "\n";
  return WriteFileAtomically(run_dir_ / kPending, text.str());
}

std::optional<uint64_t> ApprovalBox::Pending() const {
  std::ifstream in(run_dir_ / kPending);
  std::string word;
  uint64_t version = 0;
  if (in >> word >> version && word == "version") return version;
  return std::nullopt;
}

std::optional<ApprovalVerdict> ApprovalBox::Verdict(uint64_t version) const {
  std::ifstream in(run_dir_ / kApprovals);
  std::optional<ApprovalVerdict> verdict;
  for (std::string line; std::getline(in, line);) {
    std::istringstream row(line);
    uint64_t v = 0;
    std::string word;
    if (!(row >> v >> word) || v != version) continue;
    if (word == "approve") {
      verdict = ApprovalVerdict{.approved = true};
    } else if (word == "reject") {
      std::string reason;
      std::getline(row >> std::ws, reason);
      verdict = ApprovalVerdict{.approved = false, .reason = reason};
    }
  }
  return verdict;
}

Status ApprovalBox::Give(uint64_t version,
                         const ApprovalVerdict& verdict) const {
  if (verdict.reason.find('\n') != std::string::npos)
    return InvalidArgumentError("a rejection reason must be one line");
  std::ofstream out(run_dir_ / kApprovals, std::ios::app);
  out << version << (verdict.approved ? " approve" : " reject");
  if (!verdict.approved) out << " " << verdict.reason;
  out << "\n" << std::flush;
  if (!out)
    return IoError("cannot append to '" + (run_dir_ / kApprovals).string() +
                   "'");
  return OkStatus();
}

void ApprovalBox::Clear() const {
  std::error_code ignored;
  std::filesystem::remove(run_dir_ / kPending, ignored);
}

}  // namespace remps
