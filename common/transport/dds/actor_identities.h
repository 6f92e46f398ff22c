// Which actor a secured participant is, from what the security handshake
// proves. The PKI-DH plugin makes a participant's GUID prefix begin with its
// certificate's subject: byte 0 is 0x80 | the first 7 bits of SHA-256 of the
// subject name (DER), bytes 1–5 the next 40 bits (DDS Security 1.1
// §9.3.2.1), and a peer refuses the handshake of a participant whose prefix
// does not derive from the certificate it presents. Every message a secured
// participant sends carries that prefix, so the prefix is an authenticated
// identity: a copy of actor-1's credential used as actor 7 still sends as
// actor-1.
//
// ActorIdentities maps prefixes to actor ids from the certificates of a
// material directory (DIR/actor-<k>/cert.pem, as `remps security init` and
// `add-actor` lay them out; certificates are public, keys are not read).
//
// Thread safety: immutable after Load.

#ifndef REMPS_COMMON_TRANSPORT_DDS_ACTOR_IDENTITIES_H_
#define REMPS_COMMON_TRANSPORT_DDS_ACTOR_IDENTITIES_H_

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>

#include "common/base/status.h"
#include "common/transport/messages.h"

namespace remps {

// The six bytes a participant authenticated with the certificate in
// `certificate_pem` has at the start of its GUID prefix. Fails naming the
// file if it cannot be read or holds no certificate.
Result<std::array<uint8_t, 6>> AuthenticatedPrefixHead(
    const std::filesystem::path& certificate_pem);

class ActorIdentities {
 public:
  // Every actor-<k> identity of `material_dir`; fails naming a certificate
  // that cannot be read, or when there is none.
  static Result<ActorIdentities> Load(
      const std::filesystem::path& material_dir);

  // The actor `sender` is authenticated as; none for a participant of no
  // actor identity (the learner, the configurator, a stranger).
  std::optional<uint32_t> ActorOf(const ParticipantId& sender) const;

  size_t size() const { return actor_of_.size(); }

 private:
  std::map<std::array<uint8_t, 6>, uint32_t> actor_of_;
};

}  // namespace remps

#endif  // REMPS_COMMON_TRANSPORT_DDS_ACTOR_IDENTITIES_H_
