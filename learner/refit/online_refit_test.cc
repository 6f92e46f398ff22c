#include "learner/refit/online_refit.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "common/base/random.h"
#include "common/base/status_matchers.h"
#include "common/config/experiment_config.h"

namespace remps {
namespace {

namespace fs = std::filesystem;

// s' = s + 0.1 A s + b a + c ω + noise: the system the samples come from.
TransitionBatch Iteration(uint64_t k, double c0, size_t n) {
  Rng rng(DeriveSeed(17, {k}));
  TransitionBatch batch(2, 1, n);
  for (size_t i = 0; i < n; ++i) {
    const double s[2] = {rng.Normal(), rng.Normal()};
    const double a = rng.Uniform() < 0.5 ? -1.0 : 1.0, omega = 1.0 + 0.1 * k;
    const double next[2] = {
        s[0] + 0.1 * s[1] + 0.3 * a + c0 * omega + 0.05 * rng.Normal(),
        s[1] - 0.2 * s[0] - 0.5 * a + 0.4 * omega + 0.2 * rng.Normal()};
    batch.Append(s, std::vector<double>{a}, next, 0.0, DoneFlag::kRunning, i,
                 0.0);
  }
  return batch;
}

std::vector<double> Omega(uint64_t k) { return {1.0 + 0.1 * k}; }

// A model fitted to the system with c0 = 0.2, as if from a first data set.
GaussianMlpModel StartingModel() {
  ModelDataset data{.state_dim = 2, .action_dim = 1, .configuration_dim = 1};
  Rng rng(5);
  for (int i = 0; i < 4000; ++i) {
    const double s[2] = {rng.Normal(), rng.Normal()};
    const double a = rng.Uniform() < 0.5 ? -1.0 : 1.0,
                 omega = 2 * rng.Uniform();
    const double next[2] = {
        s[0] + 0.1 * s[1] + 0.3 * a + 0.2 * omega + 0.05 * rng.Normal(),
        s[1] - 0.2 * s[0] - 0.5 * a + 0.4 * omega + 0.2 * rng.Normal()};
    data.Append(s, std::vector<double>{a}, next, std::vector<double>{omega});
  }
  auto fitted =
      FitGaussianMlpModel(data, {.hidden = {}, .epochs = 5, .seed = 2});
  EXPECT_TRUE(fitted.has_value());
  return std::move(fitted->model);
}

config::ExperimentConfig Config(const std::string& refit) {
  return *ParseExperimentConfig(
      R"pb(name: "refit"
           environment { cartpole {} }
           policy { linear_softmax {} }
           algorithm { remps { projection: PROJECTION_STATE_KERNEL } }
           seed: 9
           model { learned_model_path: "unused.pb" refit {)pb" +
          refit + " } }",
      "test");
}

std::vector<std::string> Lines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// model.csv without its timing columns, which differ from run to run.
std::vector<std::string> RowsWithoutTimes(const fs::path& path) {
  std::vector<std::string> rows = Lines(path);
  for (std::string& row : rows) {
    for (int cut = 0; cut < 2; ++cut) row = row.substr(0, row.rfind(','));
  }
  return rows;
}

class OnlineRefitTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("remps_refit_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Iterations [from, to) as the runner drives them, saving the checkpoint.
  static void Drive(OnlineRefit& refit, uint64_t from, uint64_t to,
                    uint64_t total, state::Checkpoint& checkpoint) {
    for (uint64_t k = from; k < to; ++k) {
      ASSERT_TRUE(refit.BeforeStep(k).has_value());
      ASSERT_TRUE(
          refit.AddIteration(k, Omega(k), Iteration(k, 0.5, 600)).has_value());
      checkpoint.Clear();
      refit.SaveState(checkpoint);
      ASSERT_TRUE(refit.AfterCheckpoint(k + 1, total).has_value());
    }
  }

  fs::path dir_;
};

TEST_F(OnlineRefitTest, RefitsOnScheduleOnTheWindowAndHoldsOutTheNewest) {
  auto refit = OnlineRefit::Create(
      Config(
          "every: 2 window_transitions: 1800 epochs: 20 learning_rate: 0.01"),
      StartingModel(), "linear", dir_);
  ASSERT_TRUE(refit.has_value()) << refit.error().message();
  state::Checkpoint checkpoint;
  Drive(**refit, 0, 8, 8, checkpoint);
  // Refits after iterations 1, 3 and 5 ran through iterations 2, 4 and 6 and
  // were put in force before the steps of 3, 5 and 7.
  EXPECT_EQ((*refit)->refits(), 3u);
  const auto lines = Lines(dir_ / "model.csv");
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0].substr(0, 22), "refit,after_iteration,");
  // Refit 0 trains on iteration 0 and holds out iteration 1; later ones train
  // on the window's two older iterations (1800 transitions hold three of 600)
  // and hold out the newest.
  EXPECT_EQ(lines[1].substr(0, 14), "0,1,600,0,600,");
  EXPECT_EQ(lines[2].substr(0, 15), "1,3,1200,0,600,");
  EXPECT_EQ(lines[3].substr(0, 15), "2,5,1200,0,600,");
  // The system changed (c0 0.2 → 0.5): each refit explains the held-out
  // iteration better than the model it replaces.
  for (size_t i = 1; i < lines.size(); ++i) {
    std::vector<double> cells;
    std::stringstream row(lines[i]);
    for (std::string cell; std::getline(row, cell, ',');)
      cells.push_back(std::stod(cell));
    EXPECT_GT(cells[6], cells[5]) << lines[i];
  }
  // The checkpoint names the window, and only its recordings remain.
  const auto& saved = checkpoint.model_refit();
  EXPECT_EQ(saved.refits(), 3u);
  EXPECT_EQ(std::vector<uint64_t>(saved.window_iterations().begin(),
                                  saved.window_iterations().end()),
            (std::vector<uint64_t>{5, 6, 7}));
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir_ / "model_window"))
    files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"iteration-000005.rec",
                                             "iteration-000006.rec",
                                             "iteration-000007.rec"}));
  EXPECT_TRUE(saved.pending_iterations().empty());
  // No refit is started after the last iteration.
  EXPECT_TRUE((*refit)->BeforeStep(8).has_value());
  EXPECT_EQ(Lines(dir_ / "model.csv").size(), 4u);
}

TEST_F(OnlineRefitTest, AResumedRunRefitsExactlyAsAnUninterruptedOne) {
  const auto config =
      Config("every: 2 window_transitions: 1800 epochs: 4 initial_data: \"" +
             (dir_ / "initial").string() + "\"");
  // The initial data set: two iterations of the old system, recorded.
  {
    TransitionWindow recorder(dir_ / "initial", 1 << 20,
                              {.environment = "linear",
                               .state_dim = 2,
                               .action_dim = 1,
                               .configuration_dim = 1});
    ASSERT_TRUE(
        recorder.Add(0, Omega(0), Iteration(100, 0.2, 500)).has_value());
    ASSERT_TRUE(
        recorder.Add(1, Omega(5), Iteration(101, 0.2, 500)).has_value());
  }
  state::Checkpoint checkpoint;
  {
    fs::create_directories(dir_ / "whole");
    auto whole =
        *OnlineRefit::Create(config, StartingModel(), "linear", dir_ / "whole");
    Drive(*whole, 0, 8, 8, checkpoint);
  }
  const std::string whole_model =
      checkpoint.model_refit().model().SerializeAsString();
  {
    fs::create_directories(dir_ / "parts");
    auto first =
        *OnlineRefit::Create(config, StartingModel(), "linear", dir_ / "parts");
    // Stopped after the checkpoint of 5 iterations, with the refit started
    // after iteration 3 still running (the destructor waits for it and drops
    // it). The checkpoint names its data, and their recordings are kept
    // though iteration 1 has left the window.
    Drive(*first, 0, 5, 8, checkpoint);
  }
  EXPECT_EQ(std::vector<uint64_t>(
                checkpoint.model_refit().pending_iterations().begin(),
                checkpoint.model_refit().pending_iterations().end()),
            (std::vector<uint64_t>{1, 2, 3}));
  EXPECT_EQ(checkpoint.model_refit().window_iterations(0), 2u);
  EXPECT_TRUE(
      fs::exists(dir_ / "parts" / "model_window" / "iteration-000001.rec"));
  auto second =
      *OnlineRefit::Create(config, StartingModel(), "linear", dir_ / "parts");
  ASSERT_TRUE(second->Restore(checkpoint).has_value());
  ASSERT_TRUE(second->AfterCheckpoint(5, 8).has_value());
  Drive(*second, 5, 8, 8, checkpoint);
  EXPECT_EQ(checkpoint.model_refit().model().SerializeAsString(), whole_model);
  EXPECT_EQ(RowsWithoutTimes(dir_ / "parts" / "model.csv"),
            RowsWithoutTimes(dir_ / "whole" / "model.csv"));
  EXPECT_EQ(Lines(dir_ / "whole" / "model.csv").size(), 4u);
  // Each refit drew as many initial transitions as its window's older part
  // holds, up to the 1000 recorded.
  EXPECT_EQ(Lines(dir_ / "whole" / "model.csv")[1].substr(0, 16),
            "0,1,600,600,600,");
  EXPECT_EQ(Lines(dir_ / "whole" / "model.csv")[2].substr(0, 17),
            "1,3,1200,1000,600");
}

TEST_F(OnlineRefitTest, MissingOrDamagedDataIsRefusedByName) {
  const auto missing = OnlineRefit::Create(
      Config("initial_data: \"" + (dir_ / "none").string() + "\""),
      StartingModel(), "linear", dir_);
  ASSERT_FALSE(missing.has_value());
  EXPECT_NE(missing.error().message().find("model.refit.initial_data"),
            std::string::npos);

  auto refit =
      *OnlineRefit::Create(Config("every: 2"), StartingModel(), "linear", dir_);
  EXPECT_THAT(refit->AddIteration(0, Omega(0), TransitionBatch(3, 1, 4)),
              HasError(ErrorCode::kInvalidArgument));
  state::Checkpoint checkpoint;
  Drive(*refit, 0, 2, 4, checkpoint);
  // A window recording lost between the checkpoint and the resume.
  fs::remove(dir_ / "model_window" / "iteration-000001.rec");
  auto resumed =
      *OnlineRefit::Create(Config("every: 2"), StartingModel(), "linear", dir_);
  const Status restored = resumed->Restore(checkpoint);
  ASSERT_FALSE(restored.has_value());
  EXPECT_NE(restored.error().message().find("iteration-000001.rec"),
            std::string::npos);
  state::Checkpoint without;
  EXPECT_THAT(resumed->Restore(without), HasError(ErrorCode::kInvalidArgument));
}

}  // namespace
}  // namespace remps
