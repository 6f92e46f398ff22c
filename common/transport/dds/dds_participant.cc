#include "common/transport/dds/dds_participant.h"

#include <arpa/inet.h>
#include <fastdds/rtps/common/Locator.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <netdb.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <mutex>
#include <set>
#include <sstream>

#include "common/transport/dds/addressee_filter.h"
#include "common/transport/dds/key_material_watch.h"
#include "common/transport/dds/shared_memory_files.h"

namespace remps {
namespace {

using eprosima::fastrtps::types::ReturnCode_t;

// Readers whose content filter a writer evaluates itself: one per actor
// process of the largest run, and room for the tools beside them.
constexpr size_t kMaxFilteredReaders = 4096;

// Fast DDS keeps loaded profiles for the life of the process; load each file
// once.
Status LoadProfilesOnce(const std::filesystem::path& profiles) {
  static std::mutex mutex;
  static std::set<std::string> loaded;
  std::lock_guard lock(mutex);
  const std::string key = std::filesystem::absolute(profiles).string();
  if (loaded.count(key)) return OkStatus();
  if (!std::filesystem::exists(profiles)) {
    return NotFoundError("dds profile file '" + profiles.string() +
                         "' does not exist");
  }
  if (dds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(
          key) != ReturnCode_t::RETCODE_OK) {
    return InvalidArgumentError("dds profile file '" + profiles.string() +
                                "' could not be loaded (malformed XML?)");
  }
  loaded.insert(key);
  return OkStatus();
}

// The mode bits of `path` as four octal digits ("0666").
std::string OctalMode(std::filesystem::perms mode) {
  char text[8];
  std::snprintf(text, sizeof text, "%04o", static_cast<unsigned>(mode) & 07777);
  return text;
}

// A private key is the identity: refused when users other than its owner may
// read or change it, or replace it through a directory every user can write
// (as ssh refuses such keys).
Status CheckKeyIsPrivate(const std::filesystem::path& key,
                         const std::filesystem::path& identity_dir) {
  using std::filesystem::perms;
  std::error_code error;
  const perms key_mode = std::filesystem::status(key, error).permissions();
  if (error) {
    return IoError("security: cannot read the mode of '" + key.string() +
                   "': " + error.message());
  }
  if ((key_mode & (perms::group_all | perms::others_all)) != perms::none) {
    return MakeError(ErrorCode::kPermissionDenied,
                     "security: private key '" + key.string() + "' has mode " +
                         OctalMode(key_mode) +
                         ": users other than its owner can use or change the "
                         "identity it proves; chmod 600 '" +
                         key.string() + "'");
  }
  for (const std::filesystem::path& dir :
       {identity_dir, identity_dir.parent_path()}) {
    const perms mode = std::filesystem::status(dir, error).permissions();
    if (!error && (mode & perms::others_write) != perms::none &&
        (mode & perms::sticky_bit) == perms::none) {
      return MakeError(ErrorCode::kPermissionDenied,
                       "security: '" + dir.string() + "' has mode " +
                           OctalMode(mode) +
                           ": every user can replace the identity in it; "
                           "chmod o-w '" +
                           dir.string() + "'");
    }
  }
  return OkStatus();
}

// Adds the builtin security plugins' properties for `security` to `qos`;
// fails naming a file that is missing, or a private key others can reach.
Status AddSecurityProperties(const SecurityIdentity& security,
                             dds::DomainParticipantQos& qos) {
  const std::filesystem::path dir = std::filesystem::absolute(security.dir);
  const std::filesystem::path own = dir / security.identity;
  const std::pair<const char*, std::filesystem::path> files[] = {
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", dir / "identity_ca.pem"},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", own / "cert.pem"},
      {"dds.sec.auth.builtin.PKI-DH.private_key", own / "key.pem"},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca",
       dir / "permissions_ca.pem"},
      {"dds.sec.access.builtin.Access-Permissions.governance",
       dir / "governance.p7s"},
      {"dds.sec.access.builtin.Access-Permissions.permissions",
       own / "permissions.p7s"}};
  for (const auto& [name, path] : files) {
    if (!std::filesystem::exists(path)) {
      return NotFoundError(
          "security: '" + path.string() + "' does not exist (" +
          (std::filesystem::exists(own)
               ? std::string("the material in ") + dir.string() +
                     " is incomplete"
               : "no identity '" + security.identity + "' in " + dir.string() +
                     "; remps security add-actor makes one for an actor") +
          ")");
    }
  }
  REMPS_RETURN_IF_ERROR(CheckKeyIsPrivate(own / "key.pem", own));
  auto& properties = qos.properties().properties();
  properties.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  properties.emplace_back("dds.sec.access.plugin",
                          "builtin.Access-Permissions");
  properties.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  for (const auto& [name, path] : files)
    properties.emplace_back(name, "file://" + path.string());
  return OkStatus();
}

// The IPv4 address `host` names (a dotted address or a name the resolver
// knows); fails naming the host.
Result<std::string> ResolveIpv4(const std::string& host) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  const int error = ::getaddrinfo(host.c_str(), nullptr, &hints, &found);
  if (error != 0 || found == nullptr) {
    return NotFoundError("peer '" + host + "' cannot be resolved to an IPv4 " +
                         "address: " + ::gai_strerror(error));
  }
  char text[INET_ADDRSTRLEN] = {};
  ::inet_ntop(AF_INET,
              &reinterpret_cast<const sockaddr_in*>(found->ai_addr)->sin_addr,
              text, sizeof text);
  ::freeaddrinfo(found);
  return std::string(text);
}

// Makes `peers` the participant's initial peers: its announcements go to
// them by unicast instead of to the multicast group. Port 0 stands for the
// well-known discovery ports of the first participants of each host (as many
// as the transport's maxInitialPeersRange, 16 in remps_udp).
Status SetInitialPeers(const std::vector<std::string>& peers,
                       dds::DomainParticipantQos& qos) {
  auto& list = qos.wire_protocol().builtin.initialPeersList;
  list.clear();
  for (const std::string& peer : peers) {
    REMPS_ASSIGN_OR_RETURN(const std::string address, ResolveIpv4(peer));
    eprosima::fastrtps::rtps::Locator_t locator;
    locator.kind = LOCATOR_KIND_UDPv4;
    locator.port = 0;
    eprosima::fastrtps::rtps::IPLocator::setIPv4(locator, address);
    list.push_back(locator);
  }
  return OkStatus();
}

// Whether the participant talks over shared memory (Fast DDS's builtin
// transports include it).
bool UsesSharedMemory(const dds::DomainParticipantQos& qos) {
  if (qos.transport().use_builtin_transports) return true;
  for (const auto& transport : qos.transport().user_transports) {
    if (std::dynamic_pointer_cast<
            eprosima::fastdds::rtps::SharedMemTransportDescriptor>(transport))
      return true;
  }
  return false;
}

// Over shared memory, a participant id no earlier participant of the domain
// held (ParticipantIdClearOfOldPorts says why), claimed so that participants
// created at the same moment cannot choose the same one (ParticipantIdClaim);
// ids the profile or the peers' port ranges fix are left alone. Returns the
// claim, to be held as long as the participant lives.
std::unique_ptr<ParticipantIdClaim> ChooseParticipantId(
    uint32_t domain_id, bool peers, dds::DomainParticipantQos& qos) {
  if (peers || qos.wire_protocol().participant_id >= 0 ||
      !UsesSharedMemory(qos))
    return nullptr;
  auto claim = ParticipantIdClaim::ClaimClearId(domain_id);
  if (claim)
    qos.wire_protocol().participant_id = static_cast<int32_t>(claim->id());
  return claim;
}

}  // namespace

Result<std::unique_ptr<DdsParticipant>> DdsParticipant::Create(
    uint32_t domain_id, const std::filesystem::path& profiles,
    const std::string& profile, const std::optional<SecurityIdentity>& security,
    const std::vector<std::string>& peers, bool log_departures) {
  if (domain_id > 232) {
    return OutOfRangeError("dds domain id must be in [0, 232], got " +
                           std::to_string(domain_id));
  }
  REMPS_RETURN_IF_ERROR(LoadProfilesOnce(profiles));
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(profile, qos) !=
      ReturnCode_t::RETCODE_OK) {
    return NotFoundError("dds profile file '" + profiles.string() +
                         "' has no participant profile '" + profile + "'");
  }
  if (security) {
    REMPS_RETURN_IF_ERROR(AddSecurityProperties(*security, qos));
    WatchKeyMaterial();
  }
  if (!peers.empty()) REMPS_RETURN_IF_ERROR(SetInitialPeers(peers, qos));
  const int32_t profile_id = qos.wire_protocol().participant_id;
  std::unique_ptr<ParticipantIdClaim> claim =
      ChooseParticipantId(domain_id, !peers.empty(), qos);
  auto authentication = std::make_unique<AuthenticationCounter>(log_departures);
  dds::DomainParticipant* participant = factory->create_participant(
      static_cast<dds::DomainId_t>(domain_id), qos, authentication.get(),
      dds::StatusMask::none());
  if (participant == nullptr &&
      qos.wire_protocol().participant_id != profile_id) {
    // The chosen id was refused (a participant that claims nothing took its
    // ports meanwhile): Fast DDS's own choice then.
    qos.wire_protocol().participant_id = profile_id;
    claim.reset();
    participant = factory->create_participant(
        static_cast<dds::DomainId_t>(domain_id), qos, authentication.get(),
        dds::StatusMask::none());
  }
  if (participant == nullptr) {
    return MakeError(
        security ? ErrorCode::kPermissionDenied : ErrorCode::kInternal,
        "cannot create a dds participant with profile '" + profile +
            "' on domain " + std::to_string(domain_id) +
            (security ? " as '" + security->identity + "' of " +
                            security->dir.string() +
                            ": its certificate, key, governance or "
                            "permissions were refused (signed by another "
                            "CA? expired? tampered with?)"
                      : ""));
  }
  auto made = std::unique_ptr<DdsParticipant>(
      new DdsParticipant(participant, std::move(authentication)));
  if (security) made->identity_ = security->identity;
  made->id_claim_ = std::move(claim);
  if (participant->register_content_filter_factory(
          kAddresseeFilterClass, &AddresseeFilterFactory::Instance()) !=
      ReturnCode_t::RETCODE_OK) {
    return MakeError(ErrorCode::kInternal,
                     "cannot register the assignments' content filter");
  }
  made->publisher_ = participant->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  made->subscriber_ =
      participant->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (made->publisher_ == nullptr || made->subscriber_ == nullptr) {
    return MakeError(ErrorCode::kInternal,
                     "cannot create a dds publisher or subscriber");
  }
  return made;
}

void ReaderMatches::on_publication_matched(
    dds::DataWriter* /*writer*/, const dds::PublicationMatchedStatus& info) {
  ParticipantId participant;
  for (size_t k = 0; k < participant.size(); ++k)
    participant[k] = info.last_subscription_handle.value[k];
  std::lock_guard lock(mutex_);
  if (info.current_count_change > 0) {
    ++readers_[participant];
  } else if (info.current_count_change < 0) {
    const auto found = readers_.find(participant);
    if (found != readers_.end() && --found->second <= 0) readers_.erase(found);
  }
}

bool ReaderMatches::Contains(const ParticipantId& participant) const {
  std::lock_guard lock(mutex_);
  return readers_.count(participant) > 0;
}

bool ReaderMatches::Any() const {
  std::lock_guard lock(mutex_);
  return !readers_.empty();
}

void AuthenticationCounter::onParticipantAuthentication(
    dds::DomainParticipant* /*participant*/,
    eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) {
  if (info.status == eprosima::fastrtps::rtps::ParticipantAuthenticationInfo::
                         UNAUTHORIZED_PARTICIPANT)
    ++refused_;
}

void AuthenticationCounter::on_participant_discovery(
    dds::DomainParticipant* /*participant*/,
    eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) {
  using Info = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
  if (!log_departures_) return;
  if (info.status != Info::REMOVED_PARTICIPANT &&
      info.status != Info::DROPPED_PARTICIPANT)
    return;
  std::ostringstream guid;
  guid << info.info.m_guid.guidPrefix;
  spdlog::info("participant {} {}", guid.str(),
               info.status == Info::REMOVED_PARTICIPANT
                   ? "said it left the domain"
                   : "was dropped: its lease expired");
}

DdsParticipant::DdsParticipant(
    dds::DomainParticipant* participant,
    std::unique_ptr<AuthenticationCounter> authentication)
    : authentication_(std::move(authentication)), participant_(participant) {}

std::array<uint8_t, 12> DdsParticipant::id() const {
  std::array<uint8_t, 12> prefix;
  const auto& guid = participant_->guid().guidPrefix;
  for (size_t k = 0; k < prefix.size(); ++k) prefix[k] = guid.value[k];
  return prefix;
}

DdsParticipant::~DdsParticipant() {
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(
      participant_);
}

std::unexpected<Error> DdsParticipant::EndpointRefused(
    const char* kind, const char* verb, const std::string& topic,
    const std::string& qos_profile) const {
  if (identity_) {
    return MakeError(ErrorCode::kPermissionDenied,
                     "'" + *identity_ + "' may not " + verb + " '" + topic +
                         "' (its signed permissions do not allow it)");
  }
  return MakeError(ErrorCode::kInternal,
                   std::string("cannot create a dds ") + kind + " on '" +
                       topic + "' with profile '" + qos_profile + "'");
}

Result<dds::Topic*> DdsParticipant::GetTopic(const std::string& name,
                                             dds::TopicDataType* type) {
  dds::TypeSupport support(type);  // owns `type` from here on
  const auto found = topics_.find(name);
  if (found != topics_.end()) return found->second;
  if (support.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    return MakeError(ErrorCode::kInternal, "cannot register dds type '" +
                                               support.get_type_name() + "'");
  }
  dds::Topic* topic = participant_->create_topic(name, support.get_type_name(),
                                                 dds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) {
    return MakeError(ErrorCode::kInternal,
                     "cannot create dds topic '" + name + "'");
  }
  topics_[name] = topic;
  return topic;
}

Result<dds::TopicDescription*> DdsParticipant::GetFilteredTopic(
    dds::Topic* topic, const char* filter_class, const std::string& expression,
    const std::vector<std::string>& parameters) {
  std::string name = topic->get_name() + "|" + filter_class;
  for (const std::string& parameter : parameters) name += "|" + parameter;
  const auto found = filtered_topics_.find(name);
  if (found != filtered_topics_.end()) return found->second;
  dds::ContentFilteredTopic* filtered =
      participant_->create_contentfilteredtopic(name, topic, expression,
                                                parameters, filter_class);
  if (filtered == nullptr) {
    return MakeError(ErrorCode::kInternal,
                     "cannot create the content-filtered topic '" + name +
                         "' (" + expression + ")");
  }
  filtered_topics_[name] = filtered;
  return filtered;
}

Result<dds::DataWriterQos> DdsParticipant::WriterQos(
    const std::string& qos_profile) const {
  dds::DataWriterQos qos;
  if (publisher_->get_datawriter_qos_from_profile(qos_profile, qos) !=
      ReturnCode_t::RETCODE_OK) {
    return MakeError(
        ErrorCode::kInternal,
        "the dds profiles have no data_writer profile '" + qos_profile + "'");
  }
  qos.writer_resource_limits().reader_filters_allocation =
      eprosima::fastrtps::ResourceLimitedContainerConfig(0, kMaxFilteredReaders,
                                                         1);
  return qos;
}

}  // namespace remps
