#include "common/transport/dds/dds_participant.h"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <mutex>
#include <set>

namespace remps {
namespace {

using eprosima::fastrtps::types::ReturnCode_t;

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

}  // namespace

Result<std::unique_ptr<DdsParticipant>> DdsParticipant::Create(
    uint32_t domain_id, const std::filesystem::path& profiles,
    const std::string& profile) {
  if (domain_id > 232) {
    return OutOfRangeError("dds domain id must be in [0, 232], got " +
                           std::to_string(domain_id));
  }
  REMPS_RETURN_IF_ERROR(LoadProfilesOnce(profiles));
  dds::DomainParticipant* participant =
      dds::DomainParticipantFactory::get_instance()
          ->create_participant_with_profile(
              static_cast<dds::DomainId_t>(domain_id), profile);
  if (participant == nullptr) {
    return MakeError(ErrorCode::kInternal,
                     "cannot create a dds participant with profile '" +
                         profile + "' on domain " + std::to_string(domain_id));
  }
  auto made = std::unique_ptr<DdsParticipant>(new DdsParticipant(participant));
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

DdsParticipant::DdsParticipant(dds::DomainParticipant* participant)
    : participant_(participant) {}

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

}  // namespace remps
