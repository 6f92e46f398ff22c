#include "deploy/cli/monitor_view.h"

#include <gtest/gtest.h>

namespace remps {
namespace {

using namespace std::chrono_literals;

ProcessReport Actor(uint32_t id, double rate) {
  return {.run_id = "r",
          .role = ProcessReport::Role::kActor,
          .process_id = id,
          .policy_version = 4,
          .configuration_version = 4,
          .episodes = 1234,
          .transitions_per_second = rate,
          .idle_share = 0.25};
}

TEST(MonitorViewTest, ShowsEveryProcessWithItsStats) {
  MonitorView view;
  const auto t0 = MonitorView::Clock::now();
  view.Update(Actor(0, 9.5e6), t0);
  view.Update(Actor(1, 8.0e6), t0);
  view.Update({.run_id = "r",
               .role = ProcessReport::Role::kLearner,
               .iteration = 4,
               .transitions = 400000,
               .transitions_per_second = 5.2e6,
               .collection_s = 0.023,
               .optimisation_s = 0.006,
               .projection_s = 0.19,
               .publication_s = 0.001,
               .live_actors = 2,
               .late_batches = 3,
               .rejected_batches = 1,
               .message = "iteration done"},
              t0);
  EXPECT_FALSE(view.complete());  // the configurator is not heard of yet
  view.Update({.run_id = "r",
               .role = ProcessReport::Role::kConfigurator,
               .configuration_version = 4,
               .message = "applied version 4"},
              t0);
  EXPECT_TRUE(view.has_learner());
  EXPECT_EQ(view.actor_count(), 2u);
  EXPECT_TRUE(view.complete());
  const std::string text = view.Render(t0 + 500ms);
  EXPECT_NE(text.find("iteration 4"), std::string::npos) << text;
  EXPECT_NE(text.find("collection 23.0 ms"), std::string::npos) << text;
  EXPECT_NE(text.find("projection 190.0 ms"), std::string::npos) << text;
  EXPECT_NE(text.find("ingest 5.20 M/s"), std::string::npos) << text;
  EXPECT_NE(text.find("live actors 2"), std::string::npos) << text;
  EXPECT_NE(text.find("late batches 3"), std::string::npos) << text;
  EXPECT_NE(text.find("rejected batches 1"), std::string::npos) << text;
  EXPECT_NE(text.find("applied version 4"), std::string::npos) << text;
  EXPECT_NE(text.find("9.50 M"), std::string::npos) << text;
  EXPECT_NE(text.find("25%"), std::string::npos) << text;
  EXPECT_EQ(text.find("SILENT"), std::string::npos) << text;
}

TEST(MonitorViewTest, MarksSilentProcessesAndIgnoresOtherRuns) {
  MonitorView view("r");
  const auto t0 = MonitorView::Clock::now();
  view.Update(Actor(0, 1e6), t0);
  ProcessReport other = Actor(7, 1e6);
  other.run_id = "another";
  view.Update(other, t0);
  EXPECT_EQ(view.actor_count(), 1u);
  EXPECT_FALSE(view.has_learner());
  EXPECT_FALSE(view.complete());
  const std::string text = view.Render(t0 + 5s, 2000ms);
  EXPECT_NE(text.find("SILENT"), std::string::npos) << text;
  EXPECT_NE(text.find("learner       not heard of"), std::string::npos);
}

}  // namespace
}  // namespace remps
