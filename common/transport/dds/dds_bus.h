// The message bus (common/transport/bus.h) over Fast DDS: one DDS participant
// per bus, one DDS topic per message topic with the QoS profile of
// deploy/dds/profiles.xml that gives it the guarantees bus.h states
// (docs/wire_format.md lists them). The executables' mains build their bus
// here; nothing outside common/transport/dds sees a Fast DDS type.

#ifndef REMPS_COMMON_TRANSPORT_DDS_DDS_BUS_H_
#define REMPS_COMMON_TRANSPORT_DDS_DDS_BUS_H_

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "common/base/status.h"
#include "common/transport/bus.h"

namespace remps {

inline constexpr char kSharedMemoryProfile[] = "remps_shm";

struct DdsBusOptions {
  uint32_t domain_id = 0;          // in [0, 232]
  std::filesystem::path profiles;  // the XML profile file
  // The participant profile: remps_shm (one machine) or remps_udp (several).
  std::string participant_profile = kSharedMemoryProfile;
  // DDS Security: the directory `remps security init` made (empty: none) and
  // the identity in it this process takes (learner, configurator, monitor,
  // actor-<k>).
  std::filesystem::path security_dir;
  std::string identity;
};

// Joins the domain; fails naming the profile file, profile or domain.
Result<std::unique_ptr<Bus>> ConnectDdsBus(const DdsBusOptions& options);

}  // namespace remps

#endif  // REMPS_COMMON_TRANSPORT_DDS_DDS_BUS_H_
