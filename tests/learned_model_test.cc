// The learned-model workflow end to end through the launcher: `remps collect`
// starts recording actors, `remps fit` fits a model to their files, `remps
// evaluate` scores it against the exact model, and a distributed `remps run`
// projects with it. Every command is bounded by `timeout`; the actors of
// `collect` are the launcher's to reap, and the run's shared-memory files are
// gone at the end.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/run_files.h"
#include "tests/shm_cleanup.h"
#include "tests/test_domain.h"

namespace remps {
namespace {

namespace fs = std::filesystem;

class LearnedModelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("remps_learned_model_test_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    segments_ = SegmentsNow();
    std::ofstream(root_ / "config.txt") << R"(
      name: "learned"
      environment { cartpole {} initial_omega: 8 }
      policy { linear_softmax {} }
      algorithm { remps { epsilon: 0.01 dual_regularisation: 0.0001
                          projection: PROJECTION_STATE_KERNEL } }
      transitions_per_iteration: 4000
      iterations: 2
    )";
  }
  void TearDown() override {
    RemoveOrphanedSegments(segments_);
    fs::remove_all(root_);
  }

  std::string Remps(const std::string& args) const {
    return RempsCommand(args) + " 2>&1";
  }

  fs::path root_;
  std::set<std::string> segments_;
};

TEST_F(LearnedModelTest, CollectFitEvaluateAndRunWithTheModel) {
  const std::string config = (root_ / "config.txt").string();
  const auto [collected, collect_status] = Capture(
      Remps("collect " + config + " --out " + (root_ / "data").string() +
            " --transitions 6000 --actors 2 --omega-range 2:12"));
  ASSERT_EQ(collect_status, 0) << collected;
  EXPECT_TRUE(fs::exists(root_ / "data" / "actor-0.rec"));
  EXPECT_TRUE(fs::exists(root_ / "data" / "actor-1.rec"));
  EXPECT_NE(collected.find("in 2 files"), std::string::npos) << collected;
  // A second collection into the same directory would mix data sets.
  EXPECT_EQ(Capture(Remps("collect " + config + " --out " +
                          (root_ / "data").string() + " --transitions 10"))
                .second,
            2);

  const std::string model = (root_ / "model.pb").string();
  const auto [fitted, fit_status] =
      Capture(Remps("fit " + (root_ / "data").string() + " --out " + model +
                    " --hidden 8 --epochs 3"));
  ASSERT_EQ(fit_status, 0) << fitted;
  EXPECT_NE(fitted.find("epoch    3/3"), std::string::npos) << fitted;
  EXPECT_NE(fitted.find("held-out log-likelihood"), std::string::npos);
  // Both commands give a verdict on the model's bias in ω, in words.
  const auto has_verdict = [](const std::string& said, const char* command) {
    const std::string prefix = std::string("remps ") + command + ": ";
    return said.find(prefix + "WARNING: the model is biased in omega") !=
               std::string::npos ||
           said.find(prefix + "the omega-score is within 3 standard errors") !=
               std::string::npos;
  };
  EXPECT_TRUE(has_verdict(fitted, "fit")) << fitted;

  const auto [scored, evaluate_status] =
      Capture(Remps("evaluate " + model + " " + (root_ / "data").string() +
                    " --exact " + config));
  ASSERT_EQ(evaluate_status, 0) << scored;
  EXPECT_NE(scored.find("exact model: mean log-likelihood"), std::string::npos);
  EXPECT_TRUE(has_verdict(scored, "evaluate")) << scored;

  // A truncated recording is refused by name.
  const fs::path cut = root_ / "cut.rec";
  fs::copy_file(root_ / "data" / "actor-0.rec", cut);
  fs::resize_file(cut, fs::file_size(cut) - 5);
  const auto [refused, refused_status] = Capture(
      Remps("fit " + cut.string() + " --out " + (root_ / "x.pb").string()));
  EXPECT_EQ(refused_status, 2);
  EXPECT_NE(refused.find("cut.rec"), std::string::npos) << refused;
  EXPECT_FALSE(fs::exists(root_ / "x.pb"));

  const std::string domain = ReserveTestDomainText();
  const auto [ran, run_status] = Capture(Remps(
      "run " + config + " --actors 1 --domain " + domain + " --out " +
      (root_ / "run").string() + " --set model.learned_model_path=" + model));
  ASSERT_EQ(run_status, 0) << ran;
  EXPECT_NE(Read(root_ / "run" / "launch_config.txt").find(model),
            std::string::npos);
  EXPECT_NE(Read(root_ / "run" / "summary.txt").find("completed"),
            std::string::npos);

  // The same run refitting its model in the learner process, on the window
  // and the recorded data, and `remps evaluate` on the model in force.
  const auto [refitted, refit_status] = Capture(Remps(
      "run " + config + " --actors 1 --domain " + domain + " --out " +
      (root_ / "refit").string() + " --set model.learned_model_path=" + model +
      " --set iterations=4 --set model.refit.every=2 --set model.refit.epochs=1"
      " --set model.refit.initial_data=" +
      (root_ / "data").string()));
  ASSERT_EQ(refit_status, 0) << refitted;
  EXPECT_EQ(Rows(root_ / "refit" / "model.csv"), 2u);  // header, one refit
  const std::string window =
      (root_ / "refit" / "model_window" / "iteration-000003.rec").string();
  ASSERT_TRUE(fs::exists(window));
  const auto [in_force, in_force_status] =
      Capture(Remps("evaluate " + (root_ / "refit").string() + " " + window +
                    " --exact " + config));
  ASSERT_EQ(in_force_status, 0) << in_force;
  EXPECT_NE(in_force.find("mean omega-score d/domega log P per transition"),
            std::string::npos);
  EXPECT_NE(in_force.find("(s.e. "), std::string::npos) << in_force;
  // A run without a refit has no model of its own to evaluate.
  const auto [no_model, no_model_status] =
      Capture(Remps("evaluate " + (root_ / "run").string() + " " + window));
  EXPECT_EQ(no_model_status, 2);
  EXPECT_NE(no_model.find("does not refit a model"), std::string::npos)
      << no_model;
}

}  // namespace
}  // namespace remps
