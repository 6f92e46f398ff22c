// A Fast DDS participant with typed writers and readers, configured from an XML
// profile file (deploy/dds/profiles.xml). The only code of remps, with
// conversions.h, that includes Fast DDS; every Fast DDS return code and null
// entity becomes a remps Error here.
//
// Ownership: the participant owns its topics, publisher, subscriber, writers
// and readers; writers and readers must be destroyed before it (they hold a
// back pointer). Every blocking call takes a timeout. Thread safety: a writer
// or reader is used by one thread.

#ifndef REMPS_COMMON_TRANSPORT_DDS_DDS_PARTICIPANT_H_
#define REMPS_COMMON_TRANSPORT_DDS_DDS_PARTICIPANT_H_

#include <array>
#include <atomic>
#include <chrono>
#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "common/base/status.h"
#include "common/transport/dds/shared_memory_files.h"

namespace remps {

namespace dds = eprosima::fastdds::dds;

// The participants (GUID prefixes) whose readers a writer is matched with,
// kept from the writer's publication-matched events (Fast DDS threads).
class ReaderMatches : public dds::DataWriterListener {
 public:
  using ParticipantId = std::array<uint8_t, 12>;

  void on_publication_matched(
      dds::DataWriter* writer,
      const dds::PublicationMatchedStatus& info) override;
  bool Contains(const ParticipantId& participant) const;
  bool Any() const;

 private:
  mutable std::mutex mutex_;
  std::map<ParticipantId, int> readers_;  // matched readers per participant
};

template <typename T>
class DdsWriter {
 public:
  DdsWriter(dds::Publisher* publisher, dds::DataWriter* writer,
            std::unique_ptr<ReaderMatches> matches)
      : publisher_(publisher), writer_(writer), matches_(std::move(matches)) {}
  ~DdsWriter() { publisher_->delete_datawriter(writer_); }
  DdsWriter(const DdsWriter&) = delete;
  DdsWriter& operator=(const DdsWriter&) = delete;

  // Fails (kUnavailable) if the sample could not be queued within the profile's
  // max_blocking_time, e.g. because the readers' history is full.
  Status Write(const T& sample) {
    if (!writer_->write(const_cast<T*>(&sample))) {
      return MakeError(ErrorCode::kUnavailable,
                       "dds write on '" + writer_->get_topic()->get_name() +
                           "' timed out or failed");
    }
    return OkStatus();
  }

  // A sample of the writer's own pool (plain types only), to be filled in
  // place and passed to WriteLoan: with data-sharing the readers read it
  // where it is. Fails (kUnavailable) if no sample is free.
  Result<T*> Loan() {
    void* sample = nullptr;
    if (writer_->loan_sample(sample) != ReturnCode::RETCODE_OK) {
      return MakeError(ErrorCode::kUnavailable,
                       "no free sample to loan on '" +
                           writer_->get_topic()->get_name() + "'");
    }
    return static_cast<T*>(sample);
  }
  // Writes a sample from Loan(); the loan ends either way.
  Status WriteLoan(T* sample) {
    if (writer_->write(sample)) return OkStatus();
    void* loaned = sample;
    writer_->discard_loan(loaned);
    return MakeError(ErrorCode::kUnavailable,
                     "dds write on '" + writer_->get_topic()->get_name() +
                         "' timed out or failed");
  }

  int matched_readers() const {
    dds::PublicationMatchedStatus status;
    return writer_->get_publication_matched_status(status) ==
                   ReturnCode::RETCODE_OK
               ? status.current_count
               : 0;
  }

  // Whether a reader of `participant` (a GUID prefix) is matched: on a
  // volatile topic, only samples written from then on reach it.
  bool Reaches(const ReaderMatches::ParticipantId& participant) const {
    return matches_->Contains(participant);
  }
  bool Matched() const { return matches_->Any(); }

  // Waits until every matched reader acknowledged what was written.
  Status WaitForAcknowledgments(std::chrono::milliseconds timeout) {
    const eprosima::fastrtps::Duration_t t(
        static_cast<int32_t>(timeout.count() / 1000),
        static_cast<uint32_t>(timeout.count() % 1000) * 1'000'000u);
    if (writer_->wait_for_acknowledgments(t) != ReturnCode::RETCODE_OK) {
      return MakeError(ErrorCode::kDeadlineExceeded,
                       "dds acknowledgments timed out");
    }
    return OkStatus();
  }

 private:
  using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;
  dds::Publisher* publisher_;
  dds::DataWriter* writer_;
  std::unique_ptr<ReaderMatches> matches_;  // the writer's listener
};

template <typename T>
class DdsReader {
 public:
  DdsReader(dds::Subscriber* subscriber, dds::DataReader* reader)
      : subscriber_(subscriber), reader_(reader) {}
  ~DdsReader() { subscriber_->delete_datareader(reader_); }
  DdsReader(const DdsReader&) = delete;
  DdsReader& operator=(const DdsReader&) = delete;

  // Waits for a sample to arrive; false on timeout. Samples that arrived
  // before the call may not end the wait: always Take() afterwards, whatever
  // this returns.
  bool WaitForData(std::chrono::milliseconds timeout) {
    const eprosima::fastrtps::Duration_t t(
        static_cast<int32_t>(timeout.count() / 1000),
        static_cast<uint32_t>(timeout.count() % 1000) * 1'000'000u);
    return reader_->wait_for_unread_message(t);
  }

  // Takes the next valid sample into `out`; false if there is none. `writer`,
  // if given, receives the identity (GUID) of the writer that published it.
  bool Take(T& out, std::array<uint8_t, 16>* writer = nullptr) {
    dds::SampleInfo info;
    while (reader_->take_next_sample(&out, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      if (writer != nullptr) *writer = WriterOf(info);
      return true;
    }
    return false;
  }

  // Takes the next valid sample on loan — with data-sharing, where the writer
  // wrote it — and calls consume(sample, writer GUID) before the loan is
  // returned: `sample` is valid only during the call. False if there is none.
  template <typename Consume>
  bool TakeLoaned(Consume&& consume) {
    dds::LoanableSequence<T> data;
    dds::SampleInfoSeq infos;
    while (reader_->take(data, infos, 1) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      const bool valid = infos.length() > 0 && infos[0].valid_data;
      if (valid) consume(static_cast<const T&>(data[0]), WriterOf(infos[0]));
      reader_->return_loan(data, infos);
      if (valid) return true;
    }
    return false;
  }

  // The reader's status condition, for waiting on several readers at once.
  dds::StatusCondition& data_condition() {
    dds::StatusCondition& condition = reader_->get_statuscondition();
    condition.set_enabled_statuses(dds::StatusMask::data_available());
    return condition;
  }

  int matched_writers() const {
    dds::SubscriptionMatchedStatus status;
    return reader_->get_subscription_matched_status(status) ==
                   eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK
               ? status.current_count
               : 0;
  }

 private:
  // The identity (GUID) of the writer that published a sample.
  static std::array<uint8_t, 16> WriterOf(const dds::SampleInfo& info) {
    std::array<uint8_t, 16> writer{};
    for (size_t k = 0; k < writer.size(); ++k)
      writer[k] = info.publication_handle.value[k];
    return writer;
  }

  dds::Subscriber* subscriber_;
  dds::DataReader* reader_;
};

// The DDS Security material of one participant, as `remps security init DIR`
// lays it out: DIR/identity_ca.pem, DIR/permissions_ca.pem,
// DIR/governance.p7s and DIR/<identity>/{cert.pem,key.pem,permissions.p7s}.
struct SecurityIdentity {
  std::filesystem::path dir;
  std::string identity;  // learner, configurator, monitor, actor-<k>
};

// Counts the remote participants the security handshake refused, and logs
// those that leave: a participant that said it left (an unregistration,
// which Fast DDS 2.9 accepts unauthenticated: CVE-2023-50257) or whose lease
// expired, when asked to (the learner: a role that drops out in the middle
// of a run is worth a line; every role logging every other's departure at
// the end would not be).
class AuthenticationCounter final : public dds::DomainParticipantListener {
 public:
  explicit AuthenticationCounter(bool log_departures)
      : log_departures_(log_departures) {}
  void onParticipantAuthentication(
      dds::DomainParticipant* participant,
      eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;
  void on_participant_discovery(
      dds::DomainParticipant* participant,
      eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  uint64_t refused() const { return refused_.load(); }

 private:
  bool log_departures_;
  std::atomic<uint64_t> refused_{0};
};

class DdsParticipant {
 public:
  // Loads `profiles` (once per process) and creates a participant of `profile`
  // on `domain_id`; with `security`, authenticated (PKI-DH), under access
  // control (the signed governance and permissions) and with the governance's
  // protection (AES-GCM-GMAC). Fails naming the file, profile, domain, or the
  // security file that is missing or refused. With `peers` (host names or
  // IPv4 addresses) the participant announces itself to the participants of
  // those hosts by unicast instead of to the multicast group: discovery across
  // machines without multicast and without a discovery server, which Fast DDS
  // 2.9 cannot combine with security. Fails naming a peer that does not
  // resolve. With `log_departures`, every remote participant that leaves is
  // logged (AuthenticationCounter).
  static Result<std::unique_ptr<DdsParticipant>> Create(
      uint32_t domain_id, const std::filesystem::path& profiles,
      const std::string& profile,
      const std::optional<SecurityIdentity>& security = std::nullopt,
      const std::vector<std::string>& peers = {}, bool log_departures = false);
  ~DdsParticipant();
  DdsParticipant(const DdsParticipant&) = delete;
  DdsParticipant& operator=(const DdsParticipant&) = delete;

  // The participant's GUID prefix: how others tell its samples apart.
  std::array<uint8_t, 12> id() const;

  // Remote participants refused at authentication (secured only).
  uint64_t refused_participants() const { return authentication_->refused(); }

  // A writer / reader of topic `topic` with type support `PubSub` (a fastddsgen
  // PubSubType) and the data_writer / data_reader profile `qos_profile`.
  template <typename PubSub>
  Result<std::unique_ptr<DdsWriter<typename PubSub::type>>> CreateWriter(
      const std::string& topic, const std::string& qos_profile) {
    REMPS_ASSIGN_OR_RETURN(dds::Topic * t, GetTopic(topic, new PubSub()));
    REMPS_ASSIGN_OR_RETURN(const dds::DataWriterQos qos,
                           WriterQos(qos_profile));
    auto matches = std::make_unique<ReaderMatches>();
    dds::DataWriter* writer = publisher_->create_datawriter(
        t, qos, matches.get(), dds::StatusMask::publication_matched());
    if (writer == nullptr)
      return EndpointRefused("writer", "publish", topic, qos_profile);
    return std::make_unique<DdsWriter<typename PubSub::type>>(
        publisher_, writer, std::move(matches));
  }

  template <typename PubSub>
  Result<std::unique_ptr<DdsReader<typename PubSub::type>>> CreateReader(
      const std::string& topic, const std::string& qos_profile) {
    REMPS_ASSIGN_OR_RETURN(dds::Topic * t, GetTopic(topic, new PubSub()));
    return ReaderOn<PubSub>(t, topic, qos_profile);
  }

  // A reader of `topic` that receives only the samples the filter of class
  // `filter_class` passes for `expression` and `parameters` (a content-
  // filtered topic; the class is registered on every participant, so that a
  // writer of this process or another evaluates it before sending).
  template <typename PubSub>
  Result<std::unique_ptr<DdsReader<typename PubSub::type>>>
  CreateFilteredReader(const std::string& topic, const std::string& qos_profile,
                       const char* filter_class, const std::string& expression,
                       const std::vector<std::string>& parameters) {
    REMPS_ASSIGN_OR_RETURN(dds::Topic * t, GetTopic(topic, new PubSub()));
    REMPS_ASSIGN_OR_RETURN(
        dds::TopicDescription * filtered,
        GetFilteredTopic(t, filter_class, expression, parameters));
    return ReaderOn<PubSub>(filtered, topic, qos_profile);
  }

 private:
  // A reader of `description` (the topic named `topic`, or a filtered view of
  // it) with the data_reader profile `qos_profile`.
  template <typename PubSub>
  Result<std::unique_ptr<DdsReader<typename PubSub::type>>> ReaderOn(
      dds::TopicDescription* description, const std::string& topic,
      const std::string& qos_profile) {
    dds::DataReader* reader =
        subscriber_->create_datareader_with_profile(description, qos_profile);
    if (reader == nullptr)
      return EndpointRefused("reader", "subscribe to", topic, qos_profile);
    return std::make_unique<DdsReader<typename PubSub::type>>(subscriber_,
                                                              reader);
  }

  DdsParticipant(dds::DomainParticipant* participant,
                 std::unique_ptr<AuthenticationCounter> authentication);

  // The error of a writer or reader Fast DDS would not create: with security,
  // most likely what the identity's permissions do not allow.
  std::unexpected<Error> EndpointRefused(const char* kind, const char* verb,
                                         const std::string& topic,
                                         const std::string& qos_profile) const;
  // The topic of that name, created (and its type registered) on first use.
  // Takes ownership of `type`.
  Result<dds::Topic*> GetTopic(const std::string& name,
                               dds::TopicDataType* type);
  // The content-filtered topic of `topic` for that filter, created on first
  // use.
  Result<dds::TopicDescription*> GetFilteredTopic(
      dds::Topic* topic, const char* filter_class,
      const std::string& expression,
      const std::vector<std::string>& parameters);
  // The data_writer profile's QoS, with room for the content filters of as
  // many readers as a run has processes (Fast DDS's default evaluates those of
  // 32 readers in the writer and leaves the others to their readers).
  Result<dds::DataWriterQos> WriterQos(const std::string& qos_profile) const;

  // Outlives participant_, whose listener it is.
  std::unique_ptr<AuthenticationCounter> authentication_;
  dds::DomainParticipant* participant_;
  dds::Publisher* publisher_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, dds::Topic*> topics_;
  std::map<std::string, dds::ContentFilteredTopic*> filtered_topics_;
  std::optional<std::string> identity_;  // with security: who this is
  // The participant id's claim (shared_memory_files.h), held until the
  // participant is deleted; none where the id was not chosen here.
  std::unique_ptr<ParticipantIdClaim> id_claim_;
};

}  // namespace remps

#endif  // REMPS_COMMON_TRANSPORT_DDS_DDS_PARTICIPANT_H_
