// The worked example of docs/environments.md ("Adding your own Conf-MDP"): the
// queue, which only its own folder (common/environments/queue/) names, runs
// through every command by its registered name — collect, fit, evaluate, and
// REMPS with the learned model both in-process and with two actor processes,
// which must agree exactly. Every command is bounded by `timeout`.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/run_files.h"
#include "tests/shm_cleanup.h"
#include "tests/test_domain.h"

namespace remps {
namespace {

namespace fs = std::filesystem;

class QueueExampleTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("remps_queue_example_test_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    segments_ = SegmentsNow();
    std::ofstream(root_ / "config.txt") << R"(
      name: "queue"
      environment {
        registered { name: "queue" params { key: "holding_cost" value: 0.2 } }
        initial_omega: 0.5
      }
      policy { linear_softmax {} }
      algorithm { remps { epsilon: 0.05 dual_regularisation: 0.0001
                          projection: PROJECTION_STATE_KERNEL } }
      transitions_per_iteration: 2000
      iterations: 4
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

TEST_F(QueueExampleTest, RunsThroughEveryCommandByItsRegisteredName) {
  const std::string config = (root_ / "config.txt").string();
  const auto [collected, collect_status] = Capture(
      Remps("collect " + config + " --out " + (root_ / "data").string() +
            " --transitions 6000 --actors 2 --omega-range 0.2:1.5"));
  ASSERT_EQ(collect_status, 0) << collected;

  // Ten epochs: after three the model is so rough that REMPS's first
  // projection throws θ to 10^3–10^4, and whether the run then fails depends
  // on the CPU's rounding (it does on a Zen 4 build). This test is about the
  // commands, not about a model that rough.
  const std::string model = (root_ / "model.pb").string();
  const auto [fitted, fit_status] =
      Capture(Remps("fit " + (root_ / "data").string() + " --out " + model +
                    " --hidden 8 --epochs 10"));
  ASSERT_EQ(fit_status, 0) << fitted;
  const auto [scored, evaluate_status] =
      Capture(Remps("evaluate " + model + " " + (root_ / "data").string()));
  ASSERT_EQ(evaluate_status, 0) << scored;
  EXPECT_NE(scored.find("mean log-likelihood"), std::string::npos) << scored;

  // REMPS needs a model: the queue registers no exact one, and says so.
  const auto [no_model, no_model_status] = Capture(Remps(
      "run " + config + " --actors 0 --out " + (root_ / "exact").string()));
  EXPECT_NE(no_model_status, 0);
  EXPECT_NE(no_model.find("the queue environment has no exact model"),
            std::string::npos)
      << no_model;

  const std::string with_model = " --set model.learned_model_path=" + model;
  const auto [local, local_status] =
      Capture(Remps("run " + config + " --actors 0 --out " +
                    (root_ / "in-process").string() + with_model));
  ASSERT_EQ(local_status, 0) << local;
  const auto [distributed, distributed_status] = Capture(Remps(
      "run " + config + " --actors 2 --domain " + ReserveTestDomainText() +
      " --out " + (root_ / "two-actors").string() + with_model));
  ASSERT_EQ(distributed_status, 0) << distributed;

  const std::string reference =
      MetricsWithoutTimes(root_ / "in-process" / "metrics.csv");
  EXPECT_EQ(Rows(root_ / "in-process" / "metrics.csv"), 5u);
  EXPECT_EQ(MetricsWithoutTimes(root_ / "two-actors" / "metrics.csv"),
            reference);
  // The configuration moved from its start, inside the service-rate range.
  const auto omega = Column(root_ / "in-process" / "metrics.csv", "omega_0");
  ASSERT_EQ(omega.size(), 4u);
  EXPECT_EQ(std::stod(omega.front()), 0.5);
  EXPECT_NE(std::stod(omega.back()), 0.5);
  for (const std::string& w : omega) {
    EXPECT_GE(std::stod(w), 0.2);
    EXPECT_LE(std::stod(w), 1.5);
  }

  // `remps sweep` plays the final policy under other service rates; a faster
  // server leaves less work waiting, so the return grows with ω.
  const auto [swept, sweep_status] =
      Capture(RempsCommand("sweep " + (root_ / "in-process").string() +
                           " --omega 0.2,1.5 --episodes 50 2>/dev/null"));
  ASSERT_EQ(sweep_status, 0) << swept;
  std::istringstream rows(swept);
  std::string header, slow, fast;
  std::getline(rows, header);
  std::getline(rows, slow);
  std::getline(rows, fast);
  EXPECT_EQ(header, "omega_0,episodes,return_mean,return_ci95,length_mean");
  const auto return_of = [](const std::string& row) {
    return std::stod(row.substr(row.find(',', row.find(',') + 1) + 1));
  };
  EXPECT_LT(return_of(slow), return_of(fast)) << swept;
}

TEST_F(QueueExampleTest, AMistypedParameterIsRefusedBeforeAnythingStarts) {
  std::ofstream(root_ / "bad.txt") << R"(
    name: "queue"
    environment { registered { name: "queue"
                               params { key: "holdingcost" value: 0.2 } } }
    policy { linear_softmax {} }
    algorithm { gpomdp {} }
  )";
  const auto [out, status] =
      Capture(Remps("run " + (root_ / "bad.txt").string() +
                    " --actors 0 --out " + (root_ / "bad").string()));
  EXPECT_NE(status, 0);
  EXPECT_NE(out.find("'queue' has no parameter 'holdingcost'"),
            std::string::npos)
      << out;
  EXPECT_FALSE(fs::exists(root_ / "bad" / "metrics.csv"));
}

}  // namespace
}  // namespace remps
