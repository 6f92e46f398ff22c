// Counts the secured messages this process received and could not decode for
// want of the sender's key material. Fast DDS 2.9 reports each as the warning
// "No key material yet" (its AES-GCM-GMAC plugin): a few while a handshake is
// under way, and without end when the handshake lost an endpoint's crypto
// tokens (docs/security.md, "Known limitations"), which is how an actor tells
// a join that stalled that way (actor/join_health.h).
//
// WatchKeyMaterial() installs, once per process, a Fast DDS log consumer that
// counts those warnings and prints Fast DDS's errors as its default consumer
// does (to stderr); every other warning stays unprinted, as at Fast DDS's
// default verbosity. Secured participants call it (DdsParticipant::Create).
#ifndef REMPS_COMMON_TRANSPORT_DDS_KEY_MATERIAL_WATCH_H_
#define REMPS_COMMON_TRANSPORT_DDS_KEY_MATERIAL_WATCH_H_

#include <cstdint>

namespace remps {

void WatchKeyMaterial();

// The warnings counted since WatchKeyMaterial(); 0 before.
uint64_t UndecodableMessages();

}  // namespace remps

#endif  // REMPS_COMMON_TRANSPORT_DDS_KEY_MATERIAL_WATCH_H_
