// The message bus of a remps run: typed publishers and subscribers over the
// transport-free messages (messages.h), one topic per kind of message. The
// role cores (actor, configurator, the learner's distributed sampler) talk
// only to this interface; InProcessBus (in_process_bus.h) runs them in one
// process for tests, and the DDS bus (common/transport/dds/dds_bus.h) across
// processes and machines.
//
// Topics and their delivery guarantees (every implementation keeps them):
//   parameters, proposals, configurations   reliable; a subscriber that joins
//                                           late gets the last message first
//   assignments, reports                    reliable, in order per publisher;
//                                           only what is published after a
//                                           subscriber is matched reaches it
//   batches                                 reliable, in order per publisher;
//                                           a full subscriber makes Publish
//                                           block (bounded), never drop
//
// One rule for a failed publish, in every role: essential messages
// (parameters, proposals, configurations, assignments, batches) go through
// PublishWithRetry, which retries for a bounded time and then fails with an
// error that ends the role; reports are advisory, published once, and a
// failure is ignored (the next heartbeat carries the same news).
//
// Every wait is bounded. Ownership: publishers and subscribers must be
// destroyed before the Bus that made them. Thread safety: a publisher or a
// subscriber is used by one thread at a time; distinct ones may be used
// concurrently.

#ifndef REMPS_COMMON_TRANSPORT_BUS_H_
#define REMPS_COMMON_TRANSPORT_BUS_H_

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "common/base/status.h"
#include "common/transport/messages.h"

namespace remps {

// A message taken from a subscriber with its sender, or the error of a sample
// that arrived but is not a valid message (code kOutOfRange: a header beyond
// the wire's limits; kInvalidArgument: any other malformation).
template <typename M>
struct Delivery {
  Result<M> message;
  ParticipantId sender{};
};

template <typename M>
class Publisher {
 public:
  virtual ~Publisher() = default;

  // Queues `message` for every matched subscriber. Fails (kUnavailable) if it
  // could not be queued within the bus's blocking bound (a full subscriber).
  [[nodiscard]] virtual Status Publish(const M& message) = 0;

  // Whether a subscriber of `participant` is matched, so that what is
  // published from now on reaches it.
  virtual bool Reaches(const ParticipantId& participant) const = 0;
  // Whether any subscriber is matched.
  virtual bool Matched() const { return false; }

  // Waits until every matched subscriber has what was published (before a
  // process that just said its last word exits); kDeadlineExceeded after
  // `timeout`.
  [[nodiscard]] virtual Status WaitForAcknowledgments(
      std::chrono::milliseconds timeout) {
    (void)timeout;
    return OkStatus();
  }
};

template <typename M>
class Subscriber {
 public:
  virtual ~Subscriber() = default;

  // Waits up to `timeout` for a message; false on timeout. Messages that
  // arrived before the call may not end the wait: always Take() afterwards,
  // whatever this returns.
  virtual bool WaitForData(std::chrono::milliseconds timeout) = 0;

  // The next message, if any.
  virtual std::optional<Delivery<M>> Take() = 0;

  // Hands the memory of a message the caller is done with back to the
  // subscriber, for the next messages to reuse (batches of a steady size:
  // fresh arrays would be page-faulted and zeroed for every take). Optional.
  virtual void Recycle(M&& spent) { (void)spent; }
};

// Returns from `inner` only the assignments addressed to `actor`.
class AddressedAssignments final : public Subscriber<AssignmentMessage> {
 public:
  AddressedAssignments(std::unique_ptr<Subscriber<AssignmentMessage>> inner,
                       uint32_t actor)
      : inner_(std::move(inner)), actor_(actor) {}
  bool WaitForData(std::chrono::milliseconds timeout) override {
    return inner_->WaitForData(timeout);
  }
  std::optional<Delivery<AssignmentMessage>> Take() override {
    while (auto delivery = inner_->Take()) {
      // A malformed message is the caller's to count, whoever it was for.
      if (!delivery->message || AddressedTo(*delivery->message, actor_))
        return delivery;
    }
    return std::nullopt;
  }

 private:
  std::unique_ptr<Subscriber<AssignmentMessage>> inner_;
  uint32_t actor_;
};

// One process's connection to a run's topics. Each call makes a new endpoint.
class Bus {
 public:
  virtual ~Bus() = default;

  // This participant's id, as others see it in Delivery::sender.
  virtual ParticipantId id() const = 0;

  // Participants this one refused at authentication so far (a secured bus:
  // a certificate of another CA, or one that failed the handshake); 0 where
  // nothing authenticates. A failed handshake is counted by the side that
  // received the other's credentials and refused them, so a participant may
  // never count a stranger that refused it instead.
  virtual uint64_t refused_participants() const { return 0; }
  // Secured messages this process received and could not decode for want of
  // the sender's key material, so far (a secured DDS bus; 0 elsewhere): a few
  // during a handshake, and without end when one lost an endpoint's keys.
  virtual uint64_t undecodable_messages() const { return 0; }

  template <typename M>
  using PublisherOf = Result<std::unique_ptr<Publisher<M>>>;
  template <typename M>
  using SubscriberOf = Result<std::unique_ptr<Subscriber<M>>>;

  virtual PublisherOf<ParameterMessage> PublishParameters() = 0;
  virtual SubscriberOf<ParameterMessage> SubscribeParameters() = 0;
  // The learner's proposals of ω (outcome kProposed).
  virtual PublisherOf<ConfigurationMessage> PublishProposals() = 0;
  virtual SubscriberOf<ConfigurationMessage> SubscribeProposals() = 0;
  // The configurator's decisions (applied, clipped or rejected).
  virtual PublisherOf<ConfigurationMessage> PublishConfigurations() = 0;
  virtual SubscriberOf<ConfigurationMessage> SubscribeConfigurations() = 0;
  virtual PublisherOf<AssignmentMessage> PublishAssignments() = 0;
  // Every assignment of the run: what an actor without an id yet reads for
  // its grant, and what tests and tools watch.
  virtual SubscriberOf<AssignmentMessage> SubscribeAssignments() = 0;
  // The assignments addressed to actor `actor` (AddressedTo). The bus filters
  // where the learner writes them where it can (DDS: a content filter the
  // writer evaluates per reader), so that each assignment travels to its actor
  // only; a message that reaches the subscriber all the same is never
  // returned by Take().
  virtual SubscriberOf<AssignmentMessage> SubscribeAssignmentsTo(
      uint32_t actor) = 0;
  virtual PublisherOf<BatchMessage> PublishBatches() = 0;
  virtual SubscriberOf<BatchMessage> SubscribeBatches() = 0;
  virtual PublisherOf<ProcessReport> PublishReports() = 0;
  virtual SubscriberOf<ProcessReport> SubscribeReports() = 0;
};

// How long PublishWithRetry keeps trying: longer than any pause of an honest
// peer (a learner projecting, a subscriber starting).
inline constexpr std::chrono::seconds kPublishRetryBound{120};

// Publishes `message`, retrying a failed attempt until `bound` has passed or
// `cancelled()` is true; the error names `what` and the last failure.
template <typename M, typename Cancelled>
Status PublishWithRetry(Publisher<M>& publisher, const M& message,
                        std::string_view what, const Cancelled& cancelled,
                        std::chrono::seconds bound = kPublishRetryBound) {
  const auto deadline = std::chrono::steady_clock::now() + bound;
  while (true) {
    Status published = publisher.Publish(message);
    if (published) return published;
    if (cancelled() || std::chrono::steady_clock::now() > deadline) {
      return MakeError(ErrorCode::kUnavailable,
                       "could not publish " + std::string(what) + " within " +
                           std::to_string(bound.count()) +
                           " s: " + published.error().message());
    }
  }
}

}  // namespace remps

#endif  // REMPS_COMMON_TRANSPORT_BUS_H_
