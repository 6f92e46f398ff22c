#include "common/transport/dds/addressee_filter.h"

#include <gtest/gtest.h>

#include <fastdds/dds/core/LoanableSequence.hpp>
#include <vector>

#include "common/transport/dds/conversions.h"
#include "common/transport/messages.h"
#include "remps_topicsPubSubTypes.h"

namespace remps {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

// An assignment as the learner's writer serialises it.
std::vector<uint8_t> Serialized(const AssignmentMessage& message) {
  wire::WorkAssignment sample;
  ToWire(message, sample);
  wire::WorkAssignmentPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(
      type.getSerializedSizeProvider(&sample)());
  EXPECT_TRUE(type.serialize(&sample, &payload));
  return {payload.data, payload.data + payload.length};
}

TEST(AddresseeFilterTest, ReadsTheActorIdOfASerialisedAssignment) {
  for (const uint32_t actor : {0u, 7u, 1023u, kUnassignedActorId}) {
    const std::vector<uint8_t> bytes =
        Serialized({.run_id = "a-run-id-of-some-length",
                    .actor_id = actor,
                    .episode_ids = {1, 2, 3}});
    EXPECT_EQ(AddresseeOfSerializedAssignment(bytes.data(), bytes.size()),
              actor);
  }
}

TEST(AddresseeFilterTest, BytesThatAreNoAssignmentHaveNoAddressee) {
  const std::vector<uint8_t> bytes = Serialized({.run_id = "r", .actor_id = 3});
  EXPECT_EQ(AddresseeOfSerializedAssignment(nullptr, 0), std::nullopt);
  EXPECT_EQ(AddresseeOfSerializedAssignment(bytes.data(), 6), std::nullopt);
  // A run id whose length points past the end.
  std::vector<uint8_t> forged = bytes;
  forged[4] = forged[5] = forged[6] = 0xff;
  EXPECT_EQ(AddresseeOfSerializedAssignment(forged.data(), forged.size()),
            std::nullopt);
}

// A filter made by the factory for `parameter`, or null when it refused.
dds::IContentFilter* MakeFilter(const char* expression,
                                std::vector<const char*> parameters) {
  using Sequence = dds::LoanableSequence<const char*>;
  Sequence seq(static_cast<Sequence::size_type>(parameters.size()));
  seq.length(static_cast<Sequence::size_type>(parameters.size()));
  for (size_t k = 0; k < parameters.size(); ++k)
    seq[static_cast<Sequence::size_type>(k)] = parameters[k];
  dds::IContentFilter* filter = nullptr;
  const ReturnCode_t made =
      AddresseeFilterFactory::Instance().create_content_filter(
          kAddresseeFilterClass, "remps::wire::WorkAssignment", nullptr,
          expression, seq, filter);
  return made == ReturnCode_t::RETCODE_OK ? filter : nullptr;
}

bool Passes(const dds::IContentFilter& filter, const AssignmentMessage& m) {
  std::vector<uint8_t> bytes = Serialized(m);
  eprosima::fastrtps::rtps::SerializedPayload_t payload;
  payload.data = bytes.data();
  payload.length = static_cast<uint32_t>(bytes.size());
  const bool passes = filter.evaluate(payload, {}, {});
  payload.data = nullptr;  // not the payload's to free
  return passes;
}

TEST(AddresseeFilterTest, PassesItsActorsAssignmentsAndKeepalivesOnly) {
  dds::IContentFilter* filter = MakeFilter(kAddresseeFilterExpression, {"7"});
  ASSERT_NE(filter, nullptr);
  EXPECT_TRUE(Passes(*filter, {.run_id = "r", .actor_id = 7}));
  EXPECT_TRUE(Passes(*filter, {.run_id = "r", .actor_id = kUnassignedActorId}));
  EXPECT_FALSE(Passes(*filter, {.run_id = "r", .actor_id = 8}));
  EXPECT_FALSE(Passes(*filter, {.run_id = "r", .actor_id = 0}));
  // The same decision as the subscriber's own check.
  for (const uint32_t actor : {0u, 7u, 8u, kUnassignedActorId}) {
    const AssignmentMessage m{.run_id = "r", .actor_id = actor};
    EXPECT_EQ(Passes(*filter, m), AddressedTo(m, 7));
  }
  EXPECT_EQ(AddresseeFilterFactory::Instance().delete_content_filter(
                kAddresseeFilterClass, filter),
            ReturnCode_t::RETCODE_OK);
}

TEST(AddresseeFilterTest, TheFactoryRefusesWhatItDoesNotUnderstand) {
  EXPECT_EQ(MakeFilter("actor_id > %0", {"7"}), nullptr);
  EXPECT_EQ(MakeFilter(kAddresseeFilterExpression, {}), nullptr);
  EXPECT_EQ(MakeFilter(kAddresseeFilterExpression, {"7", "8"}), nullptr);
  EXPECT_EQ(MakeFilter(kAddresseeFilterExpression, {"seven"}), nullptr);
  EXPECT_EQ(MakeFilter(kAddresseeFilterExpression, {"-1"}), nullptr);
  EXPECT_EQ(MakeFilter(kAddresseeFilterExpression, {"4294967296"}), nullptr);
  EXPECT_EQ(MakeFilter(kAddresseeFilterExpression, {""}), nullptr);
}

}  // namespace
}  // namespace remps
