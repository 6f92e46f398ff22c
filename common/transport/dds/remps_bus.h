// The topics of a remps run and the QoS profile each uses
// (deploy/dds/profiles.xml); docs/wire_format.md lists who writes and reads
// each.

#ifndef REMPS_COMMON_TRANSPORT_DDS_REMPS_BUS_H_
#define REMPS_COMMON_TRANSPORT_DDS_REMPS_BUS_H_

namespace remps::topics {

inline constexpr char kParameters[] = "remps_parameters";  // remps_latest
inline constexpr char kProposals[] =
    "remps_configuration_proposals";  // remps_latest
inline constexpr char kConfigurations[] =
    "remps_configurations";                                  // remps_latest
inline constexpr char kAssignments[] = "remps_assignments";  // remps_stream
inline constexpr char kTransitions[] = "remps_transitions";  // remps_stream
// The same batches as blocks by data-sharing (dds_bus.h, UsesBlockWire).
inline constexpr char kTransitionBlocks[] =
    "remps_transition_blocks";                     // remps_blocks
inline constexpr char kStatus[] = "remps_status";  // remps_stream

inline constexpr char kLatestProfile[] = "remps_latest";
inline constexpr char kStreamProfile[] = "remps_stream";
inline constexpr char kBlockProfile[] = "remps_blocks";
inline constexpr char kCommandProfile[] = "remps_commands";
inline constexpr char kParticipantProfile[] = "remps_shm";

}  // namespace remps::topics

#endif  // REMPS_COMMON_TRANSPORT_DDS_REMPS_BUS_H_
