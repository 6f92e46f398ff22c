// RUN_DIR/bus.txt: where a distributed run's processes meet — DDS domain,
// profile file, participant profile, run id, discovery and the security
// material — written by remps-learner and remps-configurator into their run
// directories (so any role's directory finds the run, however it was
// started), read by `remps monitor RUN_DIR`, so that operators need not
// repeat them. One "key value" per line; written atomically.

#ifndef REMPS_COMMON_CLI_BUS_FILE_H_
#define REMPS_COMMON_CLI_BUS_FILE_H_

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/base/status.h"

namespace remps {

struct BusAddress {
  uint32_t domain_id = 0;
  std::filesystem::path profiles;
  std::string participant_profile;
  std::string run_id;
  // DDS Security material of a secured run (absolute); empty: not secured.
  std::filesystem::path security_dir;
  // Hosts of unicast discovery (--peers); empty: the profile's discovery.
  std::vector<std::string> peers;
  // IP:PORT of the run's discovery server; empty: none.
  std::string discovery_server;
};

struct BusFlags;

// The address a role started with `flags` meets its run at: absolute paths,
// and the discovery server from --discovery-server or ROS_DISCOVERY_SERVER.
BusAddress BusAddressOf(const BusFlags& flags, const std::string& run_id);

Status WriteBusFile(const std::filesystem::path& run_dir,
                    const BusAddress& address);

// Fails naming the file and the line that is missing or malformed.
Result<BusAddress> ReadBusFile(const std::filesystem::path& run_dir);

}  // namespace remps

#endif  // REMPS_COMMON_CLI_BUS_FILE_H_
