#include "deploy/cli/monitor_view.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "common/base/status_matchers.h"
#include "deploy/cli/finished_run_view.h"
#include "deploy/cli/throughput_verdict.h"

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

// The learner's last word (run_ended, no figures) leaves its final figures
// on the last frame.
TEST(MonitorViewTest, TheLastFrameShowsTheRunsFinalFigures) {
  MonitorView view;
  const auto t0 = MonitorView::Clock::now();
  view.Update({.run_id = "r",
               .role = ProcessReport::Role::kLearner,
               .iteration = 29,
               .live_actors = 2,
               .message = "iteration done",
               .completed_iterations = 30},
              t0);
  view.Update({.run_id = "r",
               .role = ProcessReport::Role::kLearner,
               .run_ended = true,
               .message = "done"},
              t0 + 10ms);
  EXPECT_TRUE(view.ended());
  EXPECT_EQ(view.learner_message(), "done");
  const std::string text = view.Render(t0 + 20ms);
  EXPECT_NE(text.find("iteration 29"), std::string::npos) << text;
  EXPECT_NE(text.find("live actors 2"), std::string::npos) << text;
}

TEST(MonitorViewTest, ManyActorsGetASummaryAndTheirSlowestAndFastestRows) {
  MonitorView view;
  const auto t0 = MonitorView::Clock::now();
  for (uint32_t id = 0; id < 256; ++id) {
    ProcessReport actor = Actor(id, 1000.0 * (id + 1));
    actor.workers = 4;
    actor.message =
        id < 3 ? std::string(kActorFailurePrefix) + "boom" : "simulating";
    // Actors 250 and up were last heard 5 s ago.
    view.Update(actor, id >= 250 ? t0 - 5s : t0);
  }
  const std::string text = view.Render(t0 + 100ms);
  EXPECT_NE(text.find("actors        256 (1024 rollout workers): 250 live "
                      "(247 simulating), 6 silent, 3 failing"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("slowest 1.0 k, median"), std::string::npos) << text;
  EXPECT_NE(text.find("fastest 256.0 k"), std::string::npos) << text;
  // Rows: the 4 slowest (0–3) and the 4 fastest (252–255), no others.
  const auto row_of = [&](uint32_t id) {
    return text.find(fmt::format("\n{:>6} ", id)) != std::string::npos;
  };
  for (uint32_t id : {0u, 3u, 252u, 255u}) EXPECT_TRUE(row_of(id)) << id;
  for (uint32_t id : {4u, 100u, 251u}) EXPECT_FALSE(row_of(id)) << id;
  EXPECT_LT(std::count(text.begin(), text.end(), '\n'), 25) << text;
}

TEST(MonitorViewTest, AnActorWhoseWorkFailedSaysWhyUnderItsRow) {
  MonitorView view;
  const auto t0 = MonitorView::Clock::now();
  ProcessReport failing = Actor(0, 1e6);
  failing.message = std::string(kActorFailurePrefix) + "episode 4: it broke";
  view.Update(failing, t0);
  view.Update(Actor(1, 1e6), t0);
  const std::string text = view.Render(t0);
  EXPECT_NE(text.find("failed: episode 4: it broke"), std::string::npos)
      << text;
  ProcessReport recovered = Actor(0, 1e6);
  recovered.message = "ready";
  view.Update(recovered, t0);
  EXPECT_EQ(view.Render(t0).find("failed:"), std::string::npos);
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

TEST(MonitorViewTest, EndToEndRatesPolicyLagAndWhatBoundsThroughput) {
  MonitorView view;
  const auto t0 = MonitorView::Clock::now();
  // The learner spends most of each iteration projecting: the actors, fast
  // while busy, sit idle.
  ProcessReport learner{.run_id = "r",
                        .role = ProcessReport::Role::kLearner,
                        .iteration = 4,
                        .transitions = 500000,
                        .transitions_per_second = 4e6,
                        .collection_s = 0.03,
                        .optimisation_s = 0.01,
                        .projection_s = 0.96,
                        .publication_s = 0.005,
                        .message = "iteration done",
                        .completed_iterations = 5};
  view.Update(learner, t0);
  ProcessReport actor = Actor(0, 4e6);
  actor.policy_version = 5;
  actor.transitions = 100000;
  view.Update(actor, t0);
  learner.completed_iterations = 6;
  learner.iteration = 5;
  learner.transitions = 600000;
  view.Update(learner, t0 + 1s);
  actor.transitions = 200000;  // 100 000 in 2 s: 50 k/s end to end
  view.Update(actor, t0 + 2s);
  const std::string text = view.Render(t0 + 2s);
  EXPECT_NE(text.find("end to end 100.0 k/s"), std::string::npos) << text;
  EXPECT_NE(text.find("50.0 k"), std::string::npos) << text;
  EXPECT_NE(text.find("projection 96%"), std::string::npos) << text;
  EXPECT_NE(text.find("bound by the learner's projection (96% of each "
                      "iteration): more actors would not help"),
            std::string::npos)
      << text;
  // Version 6 was published at t0 + 1 s; the actor still holds 5.
  EXPECT_NE(text.find("5 (1, 1.0 s)"), std::string::npos) << text;
}

TEST(ThroughputVerdictTest, NamesTheStageThatTakesTheMostWallTime) {
  IterationSplit busy{.collection_s = 0.9,
                      .publication_s = 0.01,
                      .optimisation_s = 0.05,
                      .projection_s = 0.05,
                      .simulating_share = 0.95};
  EXPECT_NE(ThroughputVerdict(busy).find("bound by simulation"),
            std::string::npos);
  EXPECT_NE(ThroughputVerdict(busy).find("more actors (on free cores) would "
                                         "help"),
            std::string::npos);
  IterationSplit idle = busy;
  idle.simulating_share = 0.2;
  EXPECT_NE(ThroughputVerdict(idle).find("bound by transport"),
            std::string::npos);
  IterationSplit held = busy;
  held.waiting_for_configurator_s = 75;
  EXPECT_NE(ThroughputVerdict(held).find("held by the configurator: no "
                                         "decision on ω for 75 s"),
            std::string::npos);
  EXPECT_EQ(StageShares(IterationSplit{}), "no iteration yet");
  EXPECT_EQ(StageShares({.collection_s = 0.5,
                         .publication_s = 0.1,
                         .optimisation_s = 0.25,
                         .projection_s = 0.25,
                         .simulating_share = 0.5}),
            "simulation 20%  transport 20%  publication 10%  optimisation "
            "25%  projection 25%");
}

TEST(FinishedRunViewTest, AFinishedRunShowsItsFinalFiguresFromItsFiles) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("remps_finished_run_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  EXPECT_FALSE(RunHasEnded(dir));
  std::ofstream(dir / "summary.txt") << "iterations {}\n";
  std::ofstream(dir / "metrics.csv")
      << "iteration,samples,return_mean,j_exact\n0,1000,10,\n1,1000,12,2.5\n";
  // Two iterations of 1 s, 0.8 s of which the projection.
  std::ofstream(dir / "status.csv")
      << "iteration,collection_s,optimisation_s,projection_s,publication_s,"
         "wall_s\n0,0.1,0.1,0.8,0.0,1.0\n1,0.1,0.1,0.8,0.0,1.0\n";
  std::ofstream(dir / "actors.csv")
      << "iteration,actor_id,live,transitions,episodes,"
         "transitions_per_second,idle_share\n"
         "1,0,1,1200,12,20000,0.9\n1,1,1,800,8,20000,0.95\n";
  EXPECT_TRUE(RunHasEnded(dir));
  const auto text = RenderFinishedRun(dir);
  ASSERT_TRUE(text.has_value()) << text.error().message();
  EXPECT_NE(text->find("2 iterations in 2.0 s"), std::string::npos) << *text;
  EXPECT_NE(text->find("2.0 k transitions, end to end 1.0 k/s"),
            std::string::npos)
      << *text;
  EXPECT_NE(text->find("projection 80%"), std::string::npos) << *text;
  EXPECT_NE(text->find("bound by the learner's projection"), std::string::npos)
      << *text;
  EXPECT_NE(text->find("return 12, exact J 2.5"), std::string::npos) << *text;
  EXPECT_NE(text->find("600"), std::string::npos) << *text;  // 1200 / 2 s
  // A malformed row is refused, naming the file and the line.
  std::ofstream(dir / "status.csv", std::ios::app) << "2,0.1\n";
  EXPECT_THAT(RenderFinishedRun(dir),
              HasError(ErrorCode::kInvalidArgument, "status.csv' line 4"));
  // So is an iteration that comes twice.
  std::ofstream(dir / "status.csv") << "iteration,wall_s\n0,1\n0,1\n";
  EXPECT_THAT(RenderFinishedRun(dir),
              HasError(ErrorCode::kInvalidArgument,
                       "status.csv' line 3: iteration 0 again"));
  // A negative duration, an actor id that is none.
  std::ofstream(dir / "status.csv") << "iteration,wall_s\n0,1\n1,-5\n";
  EXPECT_THAT(RenderFinishedRun(dir),
              HasError(ErrorCode::kInvalidArgument,
                       "status.csv' line 3: wall_s of -5 cannot be"));
  std::ofstream(dir / "status.csv") << "iteration,wall_s\n0,1\n1,1\n";
  std::ofstream(dir / "actors.csv")
      << "iteration,actor_id,live,transitions,episodes,"
         "transitions_per_second,idle_share\n1,nan,1,1,1,1,0.5\n";
  EXPECT_THAT(RenderFinishedRun(dir),
              HasError(ErrorCode::kInvalidArgument,
                       "actors.csv' line 2: 'nan' is not an actor id"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace remps
