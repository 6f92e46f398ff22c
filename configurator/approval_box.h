// Manual approval of configurations (configurator.manual_approval): before a
// decision is published, the configurator writes it to
// RUN_DIR/pending_configuration.txt and waits for an operator's verdict, which
// `remps approve RUN_DIR [--reject REASON]` appends to RUN_DIR/approvals.txt
// as one line "VERSION approve" or "VERSION reject REASON". Files rather than
// a topic: an operator needs nothing but a shell on the configurator's
// machine, and the verdicts stay in the run directory as a record.
// Transport-free; lines that do not parse are ignored.

#ifndef REMPS_CONFIGURATOR_APPROVAL_BOX_H_
#define REMPS_CONFIGURATOR_APPROVAL_BOX_H_

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "common/base/status.h"
#include "common/transport/messages.h"

namespace remps {

struct ApprovalVerdict {
  bool approved = false;
  std::string reason;  // the operator's, for a rejection
};

class ApprovalBox {
 public:
  explicit ApprovalBox(std::filesystem::path run_dir)
      : run_dir_(std::move(run_dir)) {}

  // Writes `decision` as the one waiting for a verdict.
  Status Request(const ConfigurationMessage& decision) const;

  // The verdict on `version`, if one was given (the last line for it wins).
  std::optional<ApprovalVerdict> Verdict(uint64_t version) const;

  // The version waiting for a verdict, if any (what `remps approve` reads).
  std::optional<uint64_t> Pending() const;

  // Appends a verdict on `version` (what `remps approve` writes).
  Status Give(uint64_t version, const ApprovalVerdict& verdict) const;

  // Removes the pending file once the decision is published.
  void Clear() const;

 private:
  std::filesystem::path run_dir_;
};

}  // namespace remps

#endif  // REMPS_CONFIGURATOR_APPROVAL_BOX_H_
