#include "configurator/configurator_role.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "common/transport/in_process_bus.h"

namespace remps {
namespace {

using namespace std::chrono_literals;

// The configurator's watch of its own join (a secured bus's handshake can
// leave its decisions unreadable to the learner), on the in-process bus.
class ConfiguratorJoinTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("remps_configurator_join_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    learner_bus_ = network_.Connect();
    proposals_ = *learner_bus_->PublishProposals();
    configurator_bus_ = network_.Connect();
    const ConfigurationSpace space{
        .names = {"force"}, .low = {0}, .high = {10}, .default_value = {5}};
    auto role = ConfiguratorRole::Create(
        *configurator_bus_, *MakeConfigurationPolicy({}, space),
        *ConfigurationHistory::Open(dir_ / "configurations.csv"),
        ApprovalBox(dir_),
        {.run_id = "run", .initial_omega = {5}, .join_window = 5s}, clock_);
    ASSERT_TRUE(role.has_value()) << role.error().message();
    role_ = std::move(*role);
  }
  void TearDown() override {
    role_.reset();
    std::filesystem::remove_all(dir_);
  }
  void Propose() {
    ASSERT_TRUE(proposals_->Publish(
        {.run_id = "run", .version = 0, .omega = {6}, .reason = "learner"}));
    ASSERT_TRUE(role_->Step());
  }

  ManualClock clock_;
  InProcessNetwork network_;
  std::filesystem::path dir_;
  std::unique_ptr<Bus> learner_bus_, configurator_bus_;
  std::unique_ptr<Publisher<ConfigurationMessage>> proposals_;
  std::unique_ptr<ConfiguratorRole> role_;
};

TEST_F(ConfiguratorJoinTest, ADecisionTheLearnerNeverMatchesIsAStalledJoin) {
  Propose();  // the learner proposes but reads no decisions
  clock_.Advance(5s);
  ASSERT_TRUE(role_->Step());
  EXPECT_FALSE(role_->StalledJoin());
  clock_.Advance(1ms);
  ASSERT_TRUE(role_->StalledJoin());
  EXPECT_EQ(*role_->StalledJoin(),
            "the learner has neither matched nor acknowledged this "
            "configurator's first decision 5 s after it was published");
}

TEST_F(ConfiguratorJoinTest, ADecisionTheLearnerReadsIsAJoinThatWorked) {
  auto decisions = *learner_bus_->SubscribeConfigurations();
  Propose();
  ASSERT_TRUE(role_->Step());
  clock_.Advance(1h);
  ASSERT_TRUE(role_->Step());
  EXPECT_FALSE(role_->StalledJoin());
  ASSERT_TRUE(decisions->Take().has_value());
}

}  // namespace
}  // namespace remps
