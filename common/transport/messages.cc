#include "common/transport/messages.h"

namespace remps {

std::string_view OutcomeName(ConfigurationMessage::Outcome outcome) {
  switch (outcome) {
    case ConfigurationMessage::Outcome::kProposed:
      return "proposed";
    case ConfigurationMessage::Outcome::kApplied:
      return "applied";
    case ConfigurationMessage::Outcome::kClipped:
      return "clipped";
    case ConfigurationMessage::Outcome::kRejected:
      return "rejected";
  }
  return "unknown";
}

}  // namespace remps
