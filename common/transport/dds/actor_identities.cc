#include "common/transport/dds/actor_identities.h"

#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/x509.h>

#include <charconv>
#include <cstdio>
#include <memory>
#include <string>

namespace remps {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
struct CertificateFree {
  void operator()(X509* c) const { X509_free(c); }
};

// k for a directory named actor-<k>.
std::optional<uint32_t> ActorIdOfDirectory(const std::string& name) {
  constexpr std::string_view kPrefix = "actor-";
  if (!name.starts_with(kPrefix) || name.size() == kPrefix.size())
    return std::nullopt;
  uint32_t id = 0;
  const char* first = name.data() + kPrefix.size();
  const char* last = name.data() + name.size();
  const auto [end, error] = std::from_chars(first, last, id);
  if (error != std::errc() || end != last) return std::nullopt;
  return id;
}

}  // namespace

Result<std::array<uint8_t, 6>> AuthenticatedPrefixHead(
    const std::filesystem::path& certificate_pem) {
  const std::unique_ptr<std::FILE, FileCloser> file(
      std::fopen(certificate_pem.c_str(), "r"));
  if (!file)
    return NotFoundError("certificate '" + certificate_pem.string() +
                         "' cannot be opened");
  const std::unique_ptr<X509, CertificateFree> certificate(
      PEM_read_X509(file.get(), nullptr, nullptr, nullptr));
  if (!certificate) {
    return InvalidArgumentError("'" + certificate_pem.string() +
                                "' holds no PEM certificate");
  }
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (X509_NAME_digest(X509_get_subject_name(certificate.get()), EVP_sha256(),
                       md, &length) != 1 ||
      length < 6) {
    return MakeError(ErrorCode::kInternal, "cannot hash the subject of '" +
                                               certificate_pem.string() + "'");
  }
  // The 47 bits after a set first bit, as the plugin lays them out.
  std::array<uint8_t, 6> head{};
  head[0] = static_cast<uint8_t>(0x80 | (md[0] >> 1));
  for (int i = 1; i < 6; ++i)
    head[i] = static_cast<uint8_t>((md[i - 1] << 7) | (md[i] >> 1));
  return head;
}

Result<ActorIdentities> ActorIdentities::Load(
    const std::filesystem::path& material_dir) {
  ActorIdentities identities;
  std::error_code error;
  for (const auto& entry :
       std::filesystem::directory_iterator(material_dir, error)) {
    const auto id = ActorIdOfDirectory(entry.path().filename().string());
    if (!id || !entry.is_directory()) continue;
    REMPS_ASSIGN_OR_RETURN(const auto head,
                           AuthenticatedPrefixHead(entry.path() / "cert.pem"));
    identities.actor_of_.emplace(head, *id);
  }
  if (error) {
    return IoError("security material '" + material_dir.string() +
                   "' cannot be read: " + error.message());
  }
  if (identities.actor_of_.empty()) {
    return NotFoundError("security material '" + material_dir.string() +
                         "' has no actor identity (actor-<k>/cert.pem)");
  }
  return identities;
}

std::optional<uint32_t> ActorIdentities::ActorOf(
    const ParticipantId& sender) const {
  std::array<uint8_t, 6> head{};
  std::copy(sender.begin(), sender.begin() + 6, head.begin());
  const auto found = actor_of_.find(head);
  if (found == actor_of_.end()) return std::nullopt;
  return found->second;
}

}  // namespace remps
