#include "learner/runner/runner.h"

#include <google/protobuf/text_format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "checkpoint.pb.h"
#include "common/base/status_matchers.h"
#include "common/config/experiment_config.h"
#include "common/model/gaussian_mlp_model.h"
#include "common/registry/registry.h"
#include "learner/runner/algorithm_factory.h"

namespace remps {
namespace {

std::string Read(const std::filesystem::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class RunnerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("remps_runner_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  static config::ExperimentConfig Config(const std::string& algorithm) {
    return *ParseExperimentConfig(R"pb(
                                        name: "test"
                                        environment {
                                          chain {}
                                          initial_omega: 0.8
                                        }
                                        policy { chain { initial_theta: 0.2 } }
                                        transitions_per_iteration: 2000
                                        iterations: 4
                                        seed: 3
                                      )pb" +
                                      algorithm,
                                  "test");
  }

  static std::vector<std::string> Lines(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }

  std::filesystem::path dir_;
};

TEST_F(RunnerTest, WritesConfigMetricsAndSummary) {
  std::vector<std::string> progress;
  const auto outcome = RunExperiment(
      Config("algorithm { remps { epsilon: 2 projection: PROJECTION_STATIONARY "
             "} }"),
      {.run_dir = dir_,
       .progress = [&](const std::string& l) { progress.push_back(l); }});
  ASSERT_TRUE(outcome.has_value()) << outcome.error().message();
  const auto lines = Lines(dir_ / "metrics.csv");
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(
      lines[0].rfind(
          "iteration,samples,episodes,return_mean,length_mean,reward_mean,"
          "j_exact,primal,eta,kl,ess,theta_0,omega_0,",
          0),
      0u);
  EXPECT_EQ(lines[1].rfind("0,2000,4,", 0), 0u) << lines[1];
  ASSERT_EQ(progress.size(), 5u);  // one line per iteration and a closing line
  // The console numbers iterations as metrics.csv does, from 0.
  EXPECT_EQ(progress[0].rfind("iteration    0 (1/4)", 0), 0u) << progress[0];
  EXPECT_EQ(progress[3].rfind("iteration    3 (4/4)", 0), 0u) << progress[3];
  EXPECT_EQ(progress[4].rfind("done: 4 iterations in ", 0), 0u) << progress[4];
  // ω by the environment's name, on the console and beside metrics.csv.
  EXPECT_NE(progress[0].find("omega [slip_probability=0.8]"), std::string::npos)
      << progress[0];
  EXPECT_EQ(Read(dir_ / "configuration.csv"),
            "column,name,unit,low,high,default\n"
            "omega_0,slip_probability,,0,1,0.8\n");
  EXPECT_TRUE(std::filesystem::exists(dir_ / "config.txt"));
  // What made the run.
  const std::string provenance = Read(dir_ / "provenance.txt");
  EXPECT_EQ(provenance.rfind("started 20", 0), 0u) << provenance;
  for (const char* line :
       {"\nremps 0.", ", commit ", "\nbuild ", ", -march ", "\nhost ",
        "\nsampler in-process, 1 sampler thread(s)\n", "\nseed "}) {
    EXPECT_NE(provenance.find(line), std::string::npos) << line << provenance;
  }
  // summary.txt for people, summary.pb.txt for programs.
  const std::string summary = Read(dir_ / "summary.txt");
  EXPECT_NE(summary.find("): completed\n"), std::string::npos) << summary;
  EXPECT_NE(summary.find("iterations  4, 8000 transitions sampled"),
            std::string::npos)
      << summary;
  EXPECT_NE(summary.find("final omega ["), std::string::npos) << summary;
  EXPECT_NE(summary.find("exact J "), std::string::npos) << summary;
  state::RunSummary record;
  ASSERT_TRUE(google::protobuf::TextFormat::ParseFromString(
      Read(dir_ / "summary.pb.txt"), &record));
  EXPECT_EQ(record.iterations_size(), 4);
  EXPECT_EQ(record.status(), "completed");
  // A large ε on the chain moves toward the global maximum θ = 1, ω = 0.
  EXPECT_GT(outcome->theta[0], 0.2);
  EXPECT_LT(outcome->omega[0], 0.8);
}

TEST_F(RunnerTest, SameConfigGivesTheSameTrajectory) {
  const auto config = Config("algorithm { gpomdp { learning_rate: 0.05 } }");
  const auto a = RunExperiment(config, {.run_dir = dir_ / "a"});
  const auto b = RunExperiment(config, {.run_dir = dir_ / "b"});
  ASSERT_TRUE(a.has_value() && b.has_value());
  EXPECT_EQ(a->theta, b->theta);
  EXPECT_EQ(a->omega, b->omega);
}

TEST_F(RunnerTest, AResumedRunEqualsAnUninterruptedOne) {
  // REMPS carries the dual's warm start and G(PO)MDP its Adam moments in the
  // checkpoint: both must continue exactly.
  for (const std::string algorithm :
       {"algorithm { remps { projection: PROJECTION_STATIONARY } }",
        "algorithm { remps { epsilon: 0.01 projection: PROJECTION_STATIONARY "
        "adaptive_epsilon { grow: 2 } } }",
        "algorithm { remps { epsilon: 0.01 projection: PROJECTION_STATIONARY "
        "adaptive_epsilon { grow: 2 prediction: ADAPTIVE_PREDICTION_PROJECTED "
        "} } }",
        "algorithm { gpomdp { learning_rate: 0.05 } }"}) {
    auto config = Config(algorithm);
    config.set_iterations(6);
    std::filesystem::remove_all(dir_);
    const auto whole = RunExperiment(config, {.run_dir = dir_ / "whole"});
    auto first_half = config;
    first_half.set_iterations(3);
    ASSERT_TRUE(
        RunExperiment(first_half, {.run_dir = dir_ / "split"}).has_value());
    std::vector<std::string> progress;
    const auto resumed = RunExperiment(
        config,
        {.run_dir = dir_ / "split",
         .resume = true,
         .progress = [&](const std::string& l) { progress.push_back(l); }});
    ASSERT_TRUE(whole.has_value() && resumed.has_value())
        << resumed.error().message();
    // The closing line reports the whole run, then the resumed part.
    ASSERT_FALSE(progress.empty());
    EXPECT_EQ(progress.back().rfind("done: 6 iterations in ", 0), 0u)
        << progress.back();
    EXPECT_NE(progress.back().find("(resumed at iteration 3: 3 iterations in "),
              std::string::npos)
        << progress.back();
    EXPECT_EQ(resumed->theta, whole->theta) << algorithm;
    EXPECT_EQ(resumed->omega, whole->omega) << algorithm;
    // provenance.txt: the start, then the resume, each with its build.
    const std::string provenance = Read(dir_ / "split" / "provenance.txt");
    EXPECT_EQ(provenance.rfind("started ", 0), 0u) << provenance;
    EXPECT_NE(provenance.find("\n\nresumed "), std::string::npos) << provenance;
    const auto a = Lines(dir_ / "whole" / "metrics.csv");
    const auto b = Lines(dir_ / "split" / "metrics.csv");
    ASSERT_EQ(a.size(), b.size());
    // The last four columns are timings, which legitimately differ.
    const auto without_times = [](std::string line) {
      for (int k = 0; k < 4; ++k) line.erase(line.rfind(','));
      return line;
    };
    for (size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(without_times(a[i]), without_times(b[i]))
          << algorithm << " row " << i;
    }
  }
}

// With an adaptive bound the KL the dual reaches (metrics.csv's kl) moves
// between iterations and stays within [min, max]; with a fixed one it does
// not move.
TEST_F(RunnerTest, AnAdaptiveBoundMovesTheKlWithinItsLimits) {
  auto kls = [&](const std::string& algorithm, const std::string& name) {
    auto config = Config(algorithm);
    config.set_iterations(12);
    EXPECT_TRUE(RunExperiment(config, {.run_dir = dir_ / name}).has_value());
    const auto lines = Lines(dir_ / name / "metrics.csv");
    std::vector<double> kl;
    for (size_t i = 1; i < lines.size(); ++i) {
      std::stringstream row(lines[i]);
      std::string cell;
      for (int c = 0; c <= 9; ++c) std::getline(row, cell, ',');
      kl.push_back(std::stod(cell));
    }
    return kl;
  };
  const auto adaptive =
      kls("algorithm { remps { epsilon: 0.01 projection: PROJECTION_STATIONARY "
          "adaptive_epsilon { min: 0.002 max: 0.05 } } }",
          "adaptive");
  const auto fixed = kls(
      "algorithm { remps { epsilon: 0.01 projection: PROJECTION_STATIONARY } }",
      "fixed");
  // The projected prediction promises what the projected parameters keep, so
  // the bound takes another path from the same start.
  const auto projected =
      kls("algorithm { remps { epsilon: 0.01 projection: PROJECTION_STATIONARY "
          "adaptive_epsilon { min: 0.002 max: 0.05 prediction: "
          "ADAPTIVE_PREDICTION_PROJECTED } } }",
          "projected");
  ASSERT_EQ(projected.size(), 12u);
  EXPECT_NE(projected, adaptive);
  for (const double kl : projected) {
    EXPECT_GE(kl, 0.002 - 1e-6);
    EXPECT_LE(kl, 0.05 + 1e-6);
  }
  ASSERT_EQ(adaptive.size(), 12u);
  ASSERT_EQ(fixed.size(), 12u);
  EXPECT_NEAR(adaptive[0], 0.01, 1e-6);  // the first step: the configured ε
  double lowest = 1, highest = 0;
  for (const double kl : adaptive) {
    lowest = std::min(lowest, kl);
    highest = std::max(highest, kl);
  }
  EXPECT_GT(highest - lowest, 1e-3) << "the bound never moved";
  EXPECT_GE(lowest, 0.002 - 1e-6);
  EXPECT_LE(highest, 0.05 + 1e-6);
  for (const double kl : fixed) EXPECT_NEAR(kl, 0.01, 1e-6);
}

TEST(AlgorithmFactoryTest, AnAdaptiveBoundIsRefusedForExactRempsAndBadLimits) {
  const auto make = [](const std::string& algorithm) {
    const auto config = *ParseExperimentConfig(
        "name: \"t\" environment { chain {} initial_omega: 0.8 } "
        "policy { chain { initial_theta: 0.2 } } " +
            algorithm,
        "t");
    auto env = MakeEnvironment(config.environment());
    auto policy = MakePolicy(config.policy(), (*env)->spec(), 1);
    return MakeAlgorithm(config, (*env)->spec(), **policy);
  };
  EXPECT_THAT(
      make("algorithm { remps { exact: true projection: "
           "PROJECTION_STATIONARY adaptive_epsilon {} } }"),
      HasError(ErrorCode::kInvalidArgument, "not algorithm.remps.exact"));
  EXPECT_THAT(make("algorithm { remps { projection: PROJECTION_STATIONARY "
                   "adaptive_epsilon { min: 0.1 max: 0.01 } } }"),
              HasError(ErrorCode::kInvalidArgument, "max must be >= min"));
  EXPECT_TRUE(make("algorithm { reps { adaptive_epsilon {} } }").has_value());
}

TEST_F(RunnerTest, ResumeRefusesAnotherConfigOrAMissingCheckpoint) {
  auto config = Config("algorithm { gpomdp {} }");
  EXPECT_EQ(
      RunExperiment(config, {.run_dir = dir_, .resume = true}).error().code(),
      ErrorCode::kNotFound);
  ASSERT_TRUE(RunExperiment(config, {.run_dir = dir_}).has_value());
  config.set_seed(99);
  const auto refused = RunExperiment(config, {.run_dir = dir_, .resume = true});
  ASSERT_FALSE(refused.has_value());
  EXPECT_NE(refused.error().message().find("seed"), std::string::npos);
}

TEST_F(RunnerTest, RefusesToOverwriteARun) {
  const auto config = Config("algorithm { gpomdp {} }");
  ASSERT_TRUE(RunExperiment(config, {.run_dir = dir_}).has_value());
  const auto again = RunExperiment(config, {.run_dir = dir_});
  ASSERT_FALSE(again.has_value());
  EXPECT_NE(again.error().message().find("already holds a run"),
            std::string::npos);
}

TEST_F(RunnerTest, StateKernelOnTheChainFailsWithTheReason) {
  const auto outcome = RunExperiment(
      Config("algorithm { remps { projection: PROJECTION_STATE_KERNEL } }"),
      {.run_dir = dir_});
  ASSERT_FALSE(outcome.has_value());
  EXPECT_EQ(outcome.error().code(), ErrorCode::kNotIdentifiable);
  EXPECT_NE(outcome.error().message().find("iteration 0 (of 4)"),
            std::string::npos);
}

// A learned cart-pole model in which the action moves the cart and ω has no
// effect at all: an affine mean with one weight, the mean of the velocity
// change W(1, action).
GaussianMlpModel FlatCartPoleModel() {
  auto flat = *GaussianMlpModel::Create(
      {.state_dim = 4,
       .action_dim = 1,
       .configuration_dim = 1,
       .input = model::MODEL_INPUT_STATE_ACTION_CONFIGURATION,
       .hidden = {}});
  std::vector<double> params = flat.network_params();
  params[1 * 6 + 4] = 1.0;
  flat.SetNetworkParams(params);
  return flat;
}

// REMPS with the state-kernel projection on the cart-pole from ω = 8, with
// `rest` (budget, iterations, model) appended.
config::ExperimentConfig CartPoleStateKernelConfig(const std::string& rest) {
  return *ParseExperimentConfig(
      R"pb(
            name: "learned"
            environment {
              cartpole {}
              initial_omega: 8
            }
            policy { linear_softmax {} }
            algorithm {
              remps { epsilon: 0.01 projection: PROJECTION_STATE_KERNEL }
            }
      )pb" +
          rest,
      "test");
}

TEST_F(RunnerTest, ALearnedModelReplacesTheExactOneInTheProjection) {
  std::filesystem::create_directories(dir_);
  // A learned model in which the action moves the cart and ω has no effect at
  // all, so the projection must leave ω where it is — unlike with the exact
  // model.
  ASSERT_TRUE(FlatCartPoleModel().Save(dir_ / "flat.pb").has_value());
  auto config = CartPoleStateKernelConfig(
      "transitions_per_iteration: 3000 iterations: 2");
  const auto exact = RunExperiment(config, {.run_dir = dir_ / "exact"});
  config.mutable_model()->set_learned_model_path((dir_ / "flat.pb").string());
  const auto learned = RunExperiment(config, {.run_dir = dir_ / "learned"});
  ASSERT_TRUE(exact.has_value()) << exact.error().message();
  ASSERT_TRUE(learned.has_value()) << learned.error().message();
  EXPECT_LT(exact->omega[0], 8.0 - 1e-4);
  EXPECT_NEAR(learned->omega[0], 8.0, 1e-6);
  EXPECT_NE(learned->theta, std::vector<double>(learned->theta.size(), 0.0));

  // A model of other dims, and a missing one, are refused by name.
  const auto other = *GaussianMlpModel::Create(
      {.state_dim = 3, .action_dim = 1, .configuration_dim = 1});
  ASSERT_TRUE(other.Save(dir_ / "other.pb").has_value());
  config.mutable_model()->set_learned_model_path((dir_ / "other.pb").string());
  const auto mismatched = RunExperiment(config, {.run_dir = dir_ / "other"});
  ASSERT_FALSE(mismatched.has_value());
  EXPECT_NE(mismatched.error().message().find("model.learned_model_path"),
            std::string::npos);
  config.mutable_model()->set_learned_model_path((dir_ / "none.pb").string());
  EXPECT_THAT(RunExperiment(config, {.run_dir = dir_ / "none"}),
              HasError(ErrorCode::kIo));
}

}  // namespace
}  // namespace remps

namespace remps {
namespace {

TEST(AlgorithmFactoryTest, BiasCorrectionNeedsTheDisjointProjection) {
  const auto config = ParseExperimentConfig(
      R"pb(name: "x"
           environment { chain {} }
           policy { chain {} }
           algorithm {
             remps {
               projection: PROJECTION_STATIONARY
               configuration_bias_correction: true
             }
           })pb",
      "test");
  ASSERT_TRUE(config.has_value());
  auto env = *MakeEnvironment(config->environment());
  auto policy = *MakePolicy(config->policy(), env->spec(), 1);
  const auto made = MakeAlgorithm(*config, env->spec(), *policy);
  ASSERT_FALSE(made.has_value());
  EXPECT_NE(made.error().message().find("PROJECTION_DISJOINT"),
            std::string::npos);
}

// The omega column of each metrics.csv row.
std::vector<double> OmegaColumn(const std::filesystem::path& metrics) {
  std::ifstream in(metrics);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');)
    names.push_back(name);
  const size_t column =
      std::find(names.begin(), names.end(), "omega_0") - names.begin();
  std::vector<double> omega;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (size_t i = 0; i <= column; ++i) std::getline(row, cell, ',');
    omega.push_back(std::stod(cell));
  }
  return omega;
}

TEST_F(RunnerTest,
       ARefittedModelLearnsWhatTheStartingOneMissedAndResumesExactly) {
  std::filesystem::create_directories(dir_);
  // The starting model says ω does nothing (as in the test above); the
  // cart-pole's own samples say otherwise.
  ASSERT_TRUE(FlatCartPoleModel().Save(dir_ / "flat.pb").has_value());
  auto config = CartPoleStateKernelConfig(
      "model { refit { every: 2 epochs: 5 learning_rate: 0.01 } } "
      "transitions_per_iteration: 2000 iterations: 6");
  config.mutable_model()->set_learned_model_path((dir_ / "flat.pb").string());
  const auto whole = RunExperiment(config, {.run_dir = dir_ / "whole"});
  ASSERT_TRUE(whole.has_value()) << whole.error().message();
  // Iterations 0-2 project with the flat model and leave ω at 8; the refit
  // after iteration 1 runs through iteration 2 and is in force from
  // iteration 3's step on.
  const std::vector<double> omega = OmegaColumn(dir_ / "whole" / "metrics.csv");
  ASSERT_EQ(omega.size(), 6u);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(omega[k], 8.0, 1e-6) << k;
  EXPECT_GT(std::abs(omega[4] - 8.0), 1e-3);
  const auto refits = Lines(dir_ / "whole" / "model.csv");
  ASSERT_EQ(refits.size(), 3u);  // header, refits after iterations 1 and 3
  EXPECT_EQ(refits[1].rfind("0,1,2000,0,2000,", 0), 0u) << refits[1];

  // Stopped with the refit due after iteration 3 not yet started: the
  // resumed run starts it and continues exactly.
  auto first_part = config;
  first_part.set_iterations(4);
  ASSERT_TRUE(
      RunExperiment(first_part, {.run_dir = dir_ / "split"}).has_value());
  EXPECT_EQ(Lines(dir_ / "split" / "model.csv").size(), 2u);
  const auto resumed =
      RunExperiment(config, {.run_dir = dir_ / "split", .resume = true});
  ASSERT_TRUE(resumed.has_value()) << resumed.error().message();
  EXPECT_EQ(resumed->theta, whole->theta);
  EXPECT_EQ(resumed->omega, whole->omega);
  const auto without_times = [](std::vector<std::string> lines, int columns) {
    for (std::string& line : lines)
      for (int k = 0; k < columns; ++k) line.erase(line.rfind(','));
    return lines;
  };
  EXPECT_EQ(without_times(Lines(dir_ / "split" / "model.csv"), 2),
            without_times(refits, 2));
  EXPECT_EQ(without_times(Lines(dir_ / "split" / "metrics.csv"), 4),
            without_times(Lines(dir_ / "whole" / "metrics.csv"), 4));
}

TEST_F(RunnerTest, ASampleSetThatDoesNotFitIsRefusedBeforeAnythingIsAllocated) {
  auto config =
      Config("algorithm { remps { projection: PROJECTION_STATIONARY } }");
  config.set_transitions_per_iteration(UINT64_MAX);
  EXPECT_THAT(RunExperiment(config, {.run_dir = dir_ / "huge"}),
              HasError(ErrorCode::kOutOfRange, "(most of it a sample set of"));
  config.set_transitions_per_iteration(1'000'000);
  config.set_memory_limit_mib(10);
  EXPECT_THAT(RunExperiment(config, {.run_dir = dir_ / "limited"}),
              HasError(ErrorCode::kOutOfRange, "the limit is 10 MiB"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "limited" / "metrics.csv"));
  config.set_memory_limit_mib(1000);
  config.set_iterations(1);
  EXPECT_TRUE(RunExperiment(config, {.run_dir = dir_ / "fits"}).has_value());
}

// 10¹⁰ weights pass no limit, whatever the sample set: the policy is counted
// from the config, before it is made.
TEST_F(RunnerTest, APolicyThatDoesNotFitIsRefusedBeforeItIsMade) {
  const auto config = ParseExperimentConfig(
      R"pb(
        name: "wide"
        environment { racing { track: "technical" } }
        policy { gaussian { hidden_units: [ 100000, 100000 ] } }
        algorithm { reps { epsilon: 0.01 } }
        transitions_per_iteration: 1000
      )pb",
      "test");
  ASSERT_TRUE(config.has_value()) << config.error().message();
  EXPECT_THAT(RunExperiment(*config, {.run_dir = dir_ / "wide"}),
              HasError(ErrorCode::kOutOfRange,
                       "(most of it a policy of 1e+10 parameters"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "wide" / "metrics.csv"));
  auto unlimited = *config;
  unlimited.set_memory_limit_mib(UINT64_MAX >> 20);
  EXPECT_THAT(RunExperiment(unlimited, {.run_dir = dir_ / "wide"}),
              HasError(ErrorCode::kOutOfRange, "at most 2147483647"));
}

// The number of per-iteration records in a run's summary.pb.txt.
size_t SummaryRecords(const std::filesystem::path& run) {
  std::ifstream in(run / "summary.pb.txt");
  size_t records = 0;
  for (std::string line; std::getline(in, line);)
    records += line.rfind("iterations {", 0) == 0;
  return records;
}

TEST_F(RunnerTest, ResumingKeepsTheWholeHistoryAndRefusesToShrinkARun) {
  auto config = Config("algorithm { gpomdp { learning_rate: 0.05 } }");
  config.set_iterations(4);
  ASSERT_TRUE(RunExperiment(config, {.run_dir = dir_}).has_value());
  ASSERT_EQ(SummaryRecords(dir_), 4u);
  const std::string metrics = Read(dir_ / "metrics.csv");
  // Resuming a complete run, or asking for fewer iterations, changes nothing.
  for (const uint32_t iterations : {4u, 3u}) {
    config.set_iterations(iterations);
    EXPECT_THAT(
        RunExperiment(config, {.run_dir = dir_, .resume = true}),
        HasError(ErrorCode::kFailedPrecondition, "4 iterations already"));
    EXPECT_EQ(Read(dir_ / "metrics.csv"), metrics);
    EXPECT_EQ(SummaryRecords(dir_), 4u);
  }
  // Extending it keeps every earlier record.
  config.set_iterations(6);
  ASSERT_TRUE(
      RunExperiment(config, {.run_dir = dir_, .resume = true}).has_value());
  EXPECT_EQ(SummaryRecords(dir_), 6u);
  std::ifstream rows(dir_ / "metrics.csv");
  size_t lines = 0;
  for (std::string line; std::getline(rows, line);) ++lines;
  EXPECT_EQ(lines, 7u);
}

}  // namespace
}  // namespace remps
