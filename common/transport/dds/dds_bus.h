// The message bus (common/transport/bus.h) over Fast DDS: one DDS participant
// per bus, one DDS topic per message topic with the QoS profile of
// deploy/dds/profiles.xml that gives it the guarantees bus.h states
// (docs/wire_format.md lists them). The executables' mains build their bus
// here; nothing outside common/transport/dds sees a Fast DDS type.

#ifndef REMPS_COMMON_TRANSPORT_DDS_DDS_BUS_H_
#define REMPS_COMMON_TRANSPORT_DDS_DDS_BUS_H_

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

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
  // Unicast discovery: hosts to announce this participant to (see
  // DdsParticipant::Create); empty: the profile's discovery.
  std::vector<std::string> peers;
  // IP:PORT of a discovery server to be a client of (sets
  // ROS_DISCOVERY_SERVER for this process); empty: the environment's.
  std::string discovery_server;
  // false: batches travel on the sequence wire only, even where the block
  // wire could carry them (a baseline; peers that do not share /dev/shm).
  bool block_batches = true;
  // Log every remote participant that leaves (the learner's).
  bool log_departures = false;
};

// How long a secured participant of `identity` waits before it joins: the
// configurator at once, the learner after 1 s, actor k after 2 s + 0.5 s ·
// (k mod 8). Fast DDS 2.9's security handshake now and then loses the crypto
// tokens of an endpoint when two participants join at the same moment, and
// that endpoint's data then never arrives (measured on a 2-core VM: 7 of 106
// secured runs with every process started at once stalled; 0 of 110 with the
// processes 1 s apart; docs/security.md). The offsets keep the roles of a run
// started at once — by `remps run`, srun or a script — out of each other's
// handshakes, whoever starts them.
std::chrono::milliseconds SecuredJoinOffset(const std::string& identity);

// Whether REMPS_SECURED_JOIN_AT_ONCE=1 is set: secured participants then join
// without their offsets, to measure the handshake race and its healing
// (deploy/bench/secured_starts.sh). Nothing else should set it.
bool SecuredJoinAtOnce();

// Whether actors on this bus send their batches as blocks by data-sharing
// (idl/remps_topics.idl, TransitionBlock): on one machine (the remps_shm
// profile) without security, which rules data-sharing out, unless
// `block_batches` is off. The learner of
// such a bus reads batches on both wires. Everywhere else batches travel as
// TransitionBatch only.
bool UsesBlockWire(const DdsBusOptions& options);

// Joins the domain (a secured participant after its join offset); fails
// naming the profile file, profile or domain.
Result<std::unique_ptr<Bus>> ConnectDdsBus(const DdsBusOptions& options);

}  // namespace remps

#endif  // REMPS_COMMON_TRANSPORT_DDS_DDS_BUS_H_
