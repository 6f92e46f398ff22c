#include "common/transport/in_process_bus.h"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <vector>

namespace remps {
namespace {

// What one subscriber has not taken yet.
template <typename M>
struct Inbox {
  ParticipantId owner{};
  std::mutex mutex;
  std::condition_variable arrived;
  std::deque<Delivery<M>> messages;

  void Put(Delivery<M> delivery) {
    {
      const std::lock_guard lock(mutex);
      messages.push_back(std::move(delivery));
    }
    arrived.notify_all();
  }
};

// One topic: its subscribers' inboxes and, for the "latest" topics, the last
// message for subscribers that join later.
template <typename M>
class Topic {
 public:
  explicit Topic(bool keeps_last) : keeps_last_(keeps_last) {}

  std::shared_ptr<Inbox<M>> Subscribe(const ParticipantId& owner) {
    auto inbox = std::make_shared<Inbox<M>>();
    inbox->owner = owner;
    const std::lock_guard lock(mutex_);
    if (last_) inbox->Put(*last_);
    inboxes_.push_back(inbox);
    return inbox;
  }

  void Publish(const M& message, const ParticipantId& sender) {
    const std::lock_guard lock(mutex_);
    const Delivery<M> delivery{.message = message, .sender = sender};
    if (keeps_last_) last_ = delivery;
    std::erase_if(inboxes_, [](const auto& weak) { return weak.expired(); });
    for (const auto& weak : inboxes_) {
      if (const auto inbox = weak.lock()) inbox->Put(delivery);
    }
  }

  bool HasSubscribers() {
    const std::lock_guard lock(mutex_);
    return std::any_of(inboxes_.begin(), inboxes_.end(),
                       [](const auto& weak) { return !weak.expired(); });
  }
  bool HasSubscriberOf(const ParticipantId& participant) {
    const std::lock_guard lock(mutex_);
    return std::any_of(inboxes_.begin(), inboxes_.end(), [&](const auto& weak) {
      const auto inbox = weak.lock();
      return inbox && inbox->owner == participant;
    });
  }

 private:
  const bool keeps_last_;
  std::mutex mutex_;
  std::vector<std::weak_ptr<Inbox<M>>> inboxes_;
  std::optional<Delivery<M>> last_;
};

template <typename M>
class InProcessPublisher final : public Publisher<M> {
 public:
  InProcessPublisher(Topic<M>& topic, ParticipantId self)
      : topic_(topic), self_(self) {}
  Status Publish(const M& message) override {
    topic_.Publish(message, self_);
    return OkStatus();
  }
  bool Reaches(const ParticipantId& participant) const override {
    return topic_.HasSubscriberOf(participant);
  }
  bool Matched() const override { return topic_.HasSubscribers(); }

 private:
  Topic<M>& topic_;
  ParticipantId self_;
};

template <typename M>
class InProcessSubscriber final : public Subscriber<M> {
 public:
  explicit InProcessSubscriber(std::shared_ptr<Inbox<M>> inbox)
      : inbox_(std::move(inbox)) {}
  bool WaitForData(std::chrono::milliseconds timeout) override {
    std::unique_lock lock(inbox_->mutex);
    return inbox_->arrived.wait_for(lock, timeout,
                                    [&] { return !inbox_->messages.empty(); });
  }
  std::optional<Delivery<M>> Take() override {
    const std::lock_guard lock(inbox_->mutex);
    if (inbox_->messages.empty()) return std::nullopt;
    Delivery<M> next = std::move(inbox_->messages.front());
    inbox_->messages.pop_front();
    return next;
  }

 private:
  std::shared_ptr<Inbox<M>> inbox_;
};

}  // namespace

struct InProcessNetwork::Topics {
  Topic<ParameterMessage> parameters{true};
  Topic<ConfigurationMessage> proposals{true};
  Topic<ConfigurationMessage> configurations{true};
  Topic<AssignmentMessage> assignments{false};
  Topic<BatchMessage> batches{false};
  Topic<ProcessReport> reports{false};
};

namespace {

class InProcessBus final : public Bus {
 public:
  InProcessBus(InProcessNetwork::Topics& topics, ParticipantId id)
      : topics_(topics), id_(id) {}
  ParticipantId id() const override { return id_; }

  PublisherOf<ParameterMessage> PublishParameters() override {
    return Pub(topics_.parameters);
  }
  SubscriberOf<ParameterMessage> SubscribeParameters() override {
    return Sub(topics_.parameters);
  }
  PublisherOf<ConfigurationMessage> PublishProposals() override {
    return Pub(topics_.proposals);
  }
  SubscriberOf<ConfigurationMessage> SubscribeProposals() override {
    return Sub(topics_.proposals);
  }
  PublisherOf<ConfigurationMessage> PublishConfigurations() override {
    return Pub(topics_.configurations);
  }
  SubscriberOf<ConfigurationMessage> SubscribeConfigurations() override {
    return Sub(topics_.configurations);
  }
  PublisherOf<AssignmentMessage> PublishAssignments() override {
    return Pub(topics_.assignments);
  }
  SubscriberOf<AssignmentMessage> SubscribeAssignments() override {
    return Sub(topics_.assignments);
  }
  SubscriberOf<AssignmentMessage> SubscribeAssignmentsTo(
      uint32_t actor) override {
    REMPS_ASSIGN_OR_RETURN(auto all, Sub(topics_.assignments));
    return std::make_unique<AddressedAssignments>(std::move(all), actor);
  }
  PublisherOf<BatchMessage> PublishBatches() override {
    return Pub(topics_.batches);
  }
  SubscriberOf<BatchMessage> SubscribeBatches() override {
    return Sub(topics_.batches);
  }
  PublisherOf<ProcessReport> PublishReports() override {
    return Pub(topics_.reports);
  }
  SubscriberOf<ProcessReport> SubscribeReports() override {
    return Sub(topics_.reports);
  }

 private:
  template <typename M>
  PublisherOf<M> Pub(Topic<M>& topic) {
    return std::make_unique<InProcessPublisher<M>>(topic, id_);
  }
  template <typename M>
  SubscriberOf<M> Sub(Topic<M>& topic) {
    return std::make_unique<InProcessSubscriber<M>>(topic.Subscribe(id_));
  }

  InProcessNetwork::Topics& topics_;
  ParticipantId id_;
};

}  // namespace

InProcessNetwork::InProcessNetwork() : topics_(std::make_unique<Topics>()) {}
InProcessNetwork::~InProcessNetwork() = default;

std::unique_ptr<Bus> InProcessNetwork::Connect() {
  const uint32_t n = next_participant_++;
  ParticipantId id{};
  for (int k = 0; k < 4; ++k) id[k] = static_cast<uint8_t>(n >> (8 * k));
  return std::make_unique<InProcessBus>(*topics_, id);
}

}  // namespace remps
