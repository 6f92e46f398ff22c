#include "common/transport/dds/dds_bus.h"

#include <atomic>
#include <cstdlib>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <optional>
#include <string_view>
#include <thread>
#include <vector>

#include "common/base/number_list.h"
#include "common/transport/dds/addressee_filter.h"
#include "common/transport/dds/conversions.h"
#include "common/transport/dds/dds_participant.h"
#include "common/transport/dds/key_material_watch.h"
#include "common/transport/dds/remps_bus.h"
#include "common/transport/dds/transition_blocks.h"
#include "remps_topicsPubSubTypes.h"

namespace remps {
namespace {

ParticipantId ParticipantOf(const std::array<uint8_t, 16>& guid) {
  ParticipantId prefix;
  std::copy(guid.begin(), guid.begin() + prefix.size(), prefix.begin());
  return prefix;
}

// FromWire of a report cannot fail; the others return a Result already.
template <typename M, typename Wire>
Result<M> Convert(const Wire& sample) {
  return FromWire(sample);
}

template <typename M, typename PubSub>
class DdsPublisher final : public Publisher<M> {
 public:
  using Wire = typename PubSub::type;
  explicit DdsPublisher(std::unique_ptr<DdsWriter<Wire>> writer)
      : writer_(std::move(writer)) {}
  Status Publish(const M& message) override {
    ToWire(message, sample_);
    return writer_->Write(sample_);
  }
  bool Reaches(const ParticipantId& participant) const override {
    return writer_->Reaches(participant);
  }
  bool Matched() const override { return writer_->Matched(); }
  Status WaitForAcknowledgments(std::chrono::milliseconds timeout) override {
    return writer_->WaitForAcknowledgments(timeout);
  }

 private:
  std::unique_ptr<DdsWriter<Wire>> writer_;
  Wire sample_;  // reused: its arrays keep their memory between writes
};

template <typename M, typename PubSub>
class DdsSubscriber final : public Subscriber<M> {
 public:
  using Wire = typename PubSub::type;
  explicit DdsSubscriber(std::unique_ptr<DdsReader<Wire>> reader)
      : reader_(std::move(reader)) {}
  bool WaitForData(std::chrono::milliseconds timeout) override {
    return reader_->WaitForData(timeout);
  }
  std::optional<Delivery<M>> Take() override {
    std::array<uint8_t, 16> writer{};
    if (!reader_->Take(sample_, &writer)) return std::nullopt;
    return Delivery<M>{.message = Convert<M>(sample_),
                       .sender = ParticipantOf(writer)};
  }

 private:
  std::unique_ptr<DdsReader<Wire>> reader_;
  Wire sample_;
};

// An actor's batches on the block wire: each block is written in place into
// the writer's pool (a loan), so nothing is serialised.
class DdsBlockPublisher final : public Publisher<BatchMessage> {
 public:
  explicit DdsBlockPublisher(
      std::unique_ptr<DdsWriter<wire::TransitionBlock>> writer)
      : writer_(std::move(writer)) {}
  // A failure after some blocks leaves the batch unfinished at the learner;
  // publishing it again starts it again from its first block.
  Status Publish(const BatchMessage& message) override {
    REMPS_ASSIGN_OR_RETURN(std::vector<BlockRange> ranges, PlanBlocks(message));
    const auto parts = static_cast<uint32_t>(ranges.size());
    for (uint32_t part = 0; part < parts; ++part) {
      REMPS_ASSIGN_OR_RETURN(wire::TransitionBlock * block, writer_->Loan());
      EncodeBlock(message, ranges[part], part, parts, *block);
      REMPS_RETURN_IF_ERROR(writer_->WriteLoan(block));
    }
    return OkStatus();
  }
  bool Reaches(const ParticipantId& participant) const override {
    return writer_->Reaches(participant);
  }
  bool Matched() const override { return writer_->Matched(); }
  Status WaitForAcknowledgments(std::chrono::milliseconds timeout) override {
    return writer_->WaitForAcknowledgments(timeout);
  }

 private:
  std::unique_ptr<DdsWriter<wire::TransitionBlock>> writer_;
};

// The learner's ingest path. Batches arrive on the sequence wire (each take
// moves the sample's arrays into the message instead of copying them, and the
// arrays of recycled batches carry the next samples) and, where the bus has
// it, on the block wire (each block is read on loan where the actor wrote it
// and copied once, into the batch).
class DdsBatchSubscriber final : public Subscriber<BatchMessage> {
 public:
  DdsBatchSubscriber(std::unique_ptr<DdsReader<wire::TransitionBatch>> reader,
                     std::unique_ptr<DdsReader<wire::TransitionBlock>> blocks)
      : reader_(std::move(reader)), blocks_(std::move(blocks)) {
    if (blocks_ != nullptr) {
      wait_set_.attach_condition(reader_->data_condition());
      wait_set_.attach_condition(blocks_->data_condition());
    }
  }
  ~DdsBatchSubscriber() override {
    if (blocks_ != nullptr) {
      wait_set_.detach_condition(reader_->data_condition());
      wait_set_.detach_condition(blocks_->data_condition());
    }
  }
  bool WaitForData(std::chrono::milliseconds timeout) override {
    if (blocks_ == nullptr) return reader_->WaitForData(timeout);
    dds::ConditionSeq active;
    return wait_set_.wait(active,
                          eprosima::fastrtps::Duration_t(
                              static_cast<double>(timeout.count()) / 1000.0)) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }
  std::optional<Delivery<BatchMessage>> Take() override {
    if (blocks_ != nullptr) {
      if (auto delivery = TakeBlocks()) return delivery;
    }
    // A sample whose arrays were taken over gets a spent batch's memory.
    if (sample_.s().capacity() == 0 && !spare_.empty()) {
      LendStorage(spare_.back(), sample_);
      spare_ids_ = std::move(spare_.back().episode_ids);
      spare_.pop_back();
    }
    std::array<uint8_t, 16> writer{};
    if (!reader_->Take(sample_, &writer)) return std::nullopt;
    return Delivery<BatchMessage>{
        .message = FromWire(std::move(sample_), std::move(spare_ids_)),
        .sender = ParticipantOf(writer)};
  }
  void Recycle(BatchMessage&& spent) override {
    if (blocks_ != nullptr) {
      assembler_.Recycle(std::move(spent.batch).ReleaseColumns());
    } else {
      spare_.push_back(std::move(spent.batch).ReleaseColumns());
    }
  }

 private:
  // The next batch the waiting blocks complete, if any.
  std::optional<Delivery<BatchMessage>> TakeBlocks() {
    std::optional<Delivery<BatchMessage>> delivery;
    while (!delivery &&
           blocks_->TakeLoaned([&](const wire::TransitionBlock& block,
                                   const BlockAssembler::WriterId& writer) {
             const uint64_t sequence = block.sequence_number();
             const uint32_t part = block.part();
             std::optional<Result<BatchMessage>> done =
                 assembler_.Add(block, writer);
             // The writer may reuse a sample once it was taken; one reused
             // while it was copied has another batch's header by now (the
             // writer writes the header first, EncodeBlock).
             std::atomic_thread_fence(std::memory_order_acquire);
             if (Volatile(block.sequence_number()) != sequence ||
                 Volatile(block.part()) != part) {
               assembler_.Drop(writer);
               done = Result<BatchMessage>(MakeError(
                   ErrorCode::kInvalidArgument,
                   "a transition block was overwritten while it was read"));
             }
             if (done) {
               delivery =
                   Delivery<BatchMessage>{.message = std::move(*done),
                                          .sender = ParticipantOf(writer)};
             }
           })) {
    }
    return delivery;
  }
  template <typename T>
  static T Volatile(const T& value) {
    return *static_cast<const volatile T*>(&value);
  }

  std::unique_ptr<DdsReader<wire::TransitionBatch>> reader_;
  std::unique_ptr<DdsReader<wire::TransitionBlock>> blocks_;  // may be null
  dds::WaitSet wait_set_;
  wire::TransitionBatch sample_;
  std::vector<TransitionBatch::OwnedColumns> spare_;
  std::vector<uint64_t> spare_ids_;
  BlockAssembler assembler_;
};

class DdsBus final : public Bus {
 public:
  DdsBus(std::unique_ptr<DdsParticipant> participant, bool block_batches)
      : participant_(std::move(participant)), block_batches_(block_batches) {}
  ParticipantId id() const override { return participant_->id(); }
  uint64_t refused_participants() const override {
    return participant_->refused_participants();
  }
  uint64_t undecodable_messages() const override {
    return UndecodableMessages();
  }

  PublisherOf<ParameterMessage> PublishParameters() override {
    return Pub<ParameterMessage, wire::ParameterUpdatePubSubType>(
        topics::kParameters, topics::kLatestProfile);
  }
  SubscriberOf<ParameterMessage> SubscribeParameters() override {
    return Sub<ParameterMessage, wire::ParameterUpdatePubSubType>(
        topics::kParameters, topics::kLatestProfile);
  }
  PublisherOf<ConfigurationMessage> PublishProposals() override {
    return Pub<ConfigurationMessage, wire::ConfigurationProposalPubSubType>(
        topics::kProposals, topics::kLatestProfile);
  }
  SubscriberOf<ConfigurationMessage> SubscribeProposals() override {
    return Sub<ConfigurationMessage, wire::ConfigurationProposalPubSubType>(
        topics::kProposals, topics::kLatestProfile);
  }
  PublisherOf<ConfigurationMessage> PublishConfigurations() override {
    return Pub<ConfigurationMessage, wire::AppliedConfigurationPubSubType>(
        topics::kConfigurations, topics::kLatestProfile);
  }
  SubscriberOf<ConfigurationMessage> SubscribeConfigurations() override {
    return Sub<ConfigurationMessage, wire::AppliedConfigurationPubSubType>(
        topics::kConfigurations, topics::kLatestProfile);
  }
  PublisherOf<AssignmentMessage> PublishAssignments() override {
    return Pub<AssignmentMessage, wire::WorkAssignmentPubSubType>(
        topics::kAssignments, topics::kCommandProfile);
  }
  SubscriberOf<AssignmentMessage> SubscribeAssignments() override {
    return Sub<AssignmentMessage, wire::WorkAssignmentPubSubType>(
        topics::kAssignments, topics::kCommandProfile);
  }
  SubscriberOf<AssignmentMessage> SubscribeAssignmentsTo(
      uint32_t actor) override {
    REMPS_ASSIGN_OR_RETURN(
        auto reader,
        participant_->CreateFilteredReader<wire::WorkAssignmentPubSubType>(
            topics::kAssignments, topics::kCommandProfile,
            kAddresseeFilterClass, kAddresseeFilterExpression,
            {std::to_string(actor)}));
    return std::make_unique<AddressedAssignments>(
        std::make_unique<
            DdsSubscriber<AssignmentMessage, wire::WorkAssignmentPubSubType>>(
            std::move(reader)),
        actor);
  }
  PublisherOf<BatchMessage> PublishBatches() override {
    if (!block_batches_) {
      return Pub<BatchMessage, wire::TransitionBatchPubSubType>(
          topics::kTransitions, topics::kStreamProfile);
    }
    REMPS_ASSIGN_OR_RETURN(
        auto writer,
        participant_->CreateWriter<wire::TransitionBlockPubSubType>(
            topics::kTransitionBlocks, topics::kBlockProfile));
    return std::make_unique<DdsBlockPublisher>(std::move(writer));
  }
  SubscriberOf<BatchMessage> SubscribeBatches() override {
    REMPS_ASSIGN_OR_RETURN(
        auto reader,
        participant_->CreateReader<wire::TransitionBatchPubSubType>(
            topics::kTransitions, topics::kStreamProfile));
    std::unique_ptr<DdsReader<wire::TransitionBlock>> blocks;
    if (block_batches_) {
      REMPS_ASSIGN_OR_RETURN(
          blocks, participant_->CreateReader<wire::TransitionBlockPubSubType>(
                      topics::kTransitionBlocks, topics::kBlockProfile));
    }
    return std::make_unique<DdsBatchSubscriber>(std::move(reader),
                                                std::move(blocks));
  }
  PublisherOf<ProcessReport> PublishReports() override {
    return Pub<ProcessReport, wire::ProcessReportPubSubType>(
        topics::kStatus, topics::kCommandProfile);
  }
  SubscriberOf<ProcessReport> SubscribeReports() override {
    return Sub<ProcessReport, wire::ProcessReportPubSubType>(
        topics::kStatus, topics::kCommandProfile);
  }

 private:
  template <typename M, typename PubSub>
  PublisherOf<M> Pub(const char* topic, const char* qos) {
    REMPS_ASSIGN_OR_RETURN(auto writer,
                           participant_->CreateWriter<PubSub>(topic, qos));
    return std::make_unique<DdsPublisher<M, PubSub>>(std::move(writer));
  }
  template <typename M, typename PubSub>
  SubscriberOf<M> Sub(const char* topic, const char* qos) {
    REMPS_ASSIGN_OR_RETURN(auto reader,
                           participant_->CreateReader<PubSub>(topic, qos));
    return std::make_unique<DdsSubscriber<M, PubSub>>(std::move(reader));
  }

  std::unique_ptr<DdsParticipant> participant_;
  bool block_batches_;  // actors publish blocks; the learner reads both wires
};

}  // namespace

bool UsesBlockWire(const DdsBusOptions& options) {
  return options.block_batches && options.security_dir.empty() &&
         options.participant_profile == kSharedMemoryProfile;
}

std::chrono::milliseconds SecuredJoinOffset(const std::string& identity) {
  using std::chrono::milliseconds;
  if (identity == "learner") return milliseconds(1000);
  if (identity.rfind("actor-", 0) == 0) {
    const std::optional<uint64_t> id = ParseUnsigned(identity.substr(6));
    return milliseconds(2000 + 500 * static_cast<int64_t>(id ? *id % 8 : 0));
  }
  return milliseconds(0);  // the configurator, the monitor
}

bool SecuredJoinAtOnce() {
  const char* value = std::getenv("REMPS_SECURED_JOIN_AT_ONCE");
  return value != nullptr && std::string_view(value) == "1";
}

Result<std::unique_ptr<Bus>> ConnectDdsBus(const DdsBusOptions& options) {
  // Fast DDS reads the variable when it creates the participant.
  if (!options.discovery_server.empty())
    ::setenv("ROS_DISCOVERY_SERVER", options.discovery_server.c_str(), 1);
  if (!options.security_dir.empty() && !SecuredJoinAtOnce()) {
    std::this_thread::sleep_for(SecuredJoinOffset(options.identity));
  }
  REMPS_ASSIGN_OR_RETURN(
      auto participant,
      DdsParticipant::Create(
          options.domain_id, options.profiles, options.participant_profile,
          options.security_dir.empty()
              ? std::nullopt
              : std::optional<SecurityIdentity>(SecurityIdentity{
                    .dir = options.security_dir, .identity = options.identity}),
          options.peers, options.log_departures));
  return std::make_unique<DdsBus>(std::move(participant),
                                  UsesBlockWire(options));
}

}  // namespace remps
