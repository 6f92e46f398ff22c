#include "deploy/cli/model_commands.h"

#include <google/protobuf/text_format.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include "common/base/data_dir.h"
#include "common/base/file_io.h"
#include "common/base/number_list.h"
#include "common/base/process.h"
#include "common/cli/command_line.h"
#include "common/record/recorded_dataset.h"
#include "common/record/transition_record.h"
#include "common/registry/registry.h"
#include "deploy/cli/launcher.h"
#include "deploy/cli/run_command.h"
#include "learner/runner/checkpoint_io.h"

namespace remps {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

int Fail(const char* command, const Error& error, int status) {
  std::fprintf(stderr, "remps %s: %s\n", command, error.message().c_str());
  return status;
}

Result<std::vector<int>> ParseHidden(const std::string& text) {
  if (text == "none") return std::vector<int>{};
  const auto values = ParseNumberList(text);
  std::vector<int> widths;
  for (const double v : values ? *values : std::vector<double>{0}) {
    if (v != std::floor(v) || v < 1 || v > 4096) {
      return InvalidArgumentError(
          "--hidden expects widths like 32,32 or none, got '" + text + "'");
    }
    widths.push_back(static_cast<int>(v));
  }
  return widths;
}

Result<model::ModelInput> ParseInput(const std::string& text,
                                     const std::string& environment) {
  if (text == "force") return model::MODEL_INPUT_STATE_FORCE;
  if (text == "state-action-configuration")
    return model::MODEL_INPUT_STATE_ACTION_CONFIGURATION;
  if (text == "auto") {
    return environment == "cartpole"
               ? model::MODEL_INPUT_STATE_FORCE
               : model::MODEL_INPUT_STATE_ACTION_CONFIGURATION;
  }
  return InvalidArgumentError(
      "--input expects auto, force or state-action-configuration, got '" +
      text + "'");
}

// Waits for every child; a failed one stops the others. Returns the exit
// status of the command.
int WaitForActors(std::vector<pid_t> children) {
  int status = 0;
  while (!children.empty()) {
    if (ShutdownRequested()) {
      StopAll(children);
      return 130;
    }
    for (auto it = children.begin(); it != children.end();) {
      int child_status = 0;
      if (waitpid(*it, &child_status, WNOHANG) == *it) {
        it = children.erase(it);
        if (!WIFEXITED(child_status) || WEXITSTATUS(child_status) != 0) {
          std::fprintf(stderr,
                       "remps collect: an actor failed; stopping the others\n");
          StopAll(children);
          return 1;
        }
      } else {
        ++it;
      }
    }
    if (!children.empty()) std::this_thread::sleep_for(50ms);
  }
  return status;
}

struct CollectFlags {
  std::string config, out, omega_range;
  std::vector<std::string> overrides;
  uint64_t transitions = 200'000, seed = 1;
  uint64_t actors = static_cast<uint64_t>(DefaultActors());
};

void AddCollectFlags(CLI::App& app, CollectFlags& flags) {
  ConfigureApp(app);
  app.add_option("CONFIG", flags.config, "experiment config")->required();
  app.add_option("--out", flags.out, "directory for actor-<k>.rec")->required();
  app.add_option("--transitions", flags.transitions, "transitions in all")
      ->check(CLI::Range(uint64_t{1}, uint64_t{1'000'000'000}));
  app.add_option("--actors", flags.actors, "recording processes")
      ->check(CLI::Range(uint64_t{1}, uint64_t{256}));
  app.add_option("--omega-range", flags.omega_range,
                 "LO:HI (or LO1,LO2:HI1,HI2): the box configurations are drawn "
                 "from (default: the configuration space)");
  app.add_option("--seed", flags.seed, "seed of the recordings");
  app.add_option("--set", flags.overrides,
                 "override one config field (repeatable)")
      ->expected(1)
      ->take_all();
}

// Creates `out`, which must hold no recordings yet, and writes the config the
// recorders read. Returns its path.
Result<fs::path> PrepareCollection(const fs::path& out,
                                   const config::ExperimentConfig& config) {
  std::error_code error;
  fs::create_directories(out, error);
  if (error) return IoError("cannot create '" + out.string() + "'");
  for (const auto& entry : fs::directory_iterator(out, error)) {
    if (entry.path().extension() == ".rec") {
      return FailedPreconditionError("'" + out.string() +
                                     "' already holds recordings; give "
                                     "another --out");
    }
  }
  const fs::path config_path = out / "collect_config.txt";
  std::string text;
  google::protobuf::TextFormat::PrintToString(config, &text);
  REMPS_RETURN_IF_ERROR(WriteFileAtomically(config_path, text));
  return config_path;
}

// One remps-actor in recording mode per actor, each with its own file.
std::vector<pid_t> StartRecorders(const CollectFlags& flags,
                                  const fs::path& config_path,
                                  uint64_t per_actor) {
  std::vector<pid_t> children;
  const fs::path actor_binary = ExecutableDir() / "remps-actor";
  for (uint64_t k = 0; k < flags.actors; ++k) {
    std::vector<std::string> argv = {
        actor_binary.string(),
        "--config",
        config_path.string(),
        "--record",
        (fs::path(flags.out) / ("actor-" + std::to_string(k) + ".rec"))
            .string(),
        "--transitions",
        std::to_string(per_actor),
        "--seed",
        std::to_string(flags.seed),
        "--actor-id",
        std::to_string(k)};
    if (!flags.omega_range.empty()) {
      argv.push_back("--omega-range");
      argv.push_back(flags.omega_range);
    }
    children.push_back(Spawn(argv));
  }
  return children;
}

}  // namespace

int CollectCommand(const std::vector<std::string>& args) {
  CLI::App app(
      "Actors record transitions under the config's initial policy "
      "and random configurations, for model fitting.",
      "remps collect");
  CollectFlags flags;
  AddCollectFlags(app, flags);
  if (const auto exit = Parse(app, args)) return *exit;
  const auto config = LoadConfigWithOverrides(flags.config, flags.overrides);
  if (!config) return Fail("collect", config.error(), 2);
  if (!flags.omega_range.empty()) {
    // Checked here, before any process starts.
    if (auto env = MakeEnvironment(config->environment()); !env)
      return Fail("collect", env.error(), 2);
  }
  const auto config_path = PrepareCollection(flags.out, *config);
  if (!config_path) {
    return Fail("collect", config_path.error(),
                config_path.error().code() == ErrorCode::kIo ? 1 : 2);
  }
  const uint64_t per_actor =
      (flags.transitions + flags.actors - 1) / flags.actors;
  std::printf("remps collect: %llu actors, %llu transitions each, into %s\n",
              static_cast<unsigned long long>(flags.actors),
              static_cast<unsigned long long>(per_actor), flags.out.c_str());
  std::fflush(stdout);
  InstallShutdownHandlers();
  const int status =
      WaitForActors(StartRecorders(flags, *config_path, per_actor));
  if (status != 0) return status;
  const auto loaded = LoadRecordings({flags.out});
  if (!loaded) return Fail("collect", loaded.error(), 1);
  std::printf("remps collect: %zu transitions in %zu files, in %s\n",
              loaded->data.size(), loaded->files.size(), flags.out.c_str());
  return 0;
}

namespace {

// A model file, or a run directory whose checkpoint holds a refitted model.
Result<GaussianMlpModel> LoadEvaluatedModel(const std::string& path) {
  if (!std::filesystem::is_directory(path)) return GaussianMlpModel::Load(path);
  REMPS_ASSIGN_OR_RETURN(
      const state::Checkpoint checkpoint,
      ReadCheckpoint(std::filesystem::path(path) / "checkpoint.pb"));
  if (!checkpoint.has_model_refit()) {
    return InvalidArgumentError(
        path + ": the run does not refit a model (no model in its checkpoint)");
  }
  return GaussianMlpModel::FromProto(checkpoint.model_refit().model());
}

// " m (s.e. e)" per configuration dimension.
void PrintScore(const OmegaScoreSummary& score) {
  for (size_t d = 0; d < score.mean.size(); ++d)
    std::printf(" %.4f (s.e. %.4f)", score.mean[d], score.standard_error[d]);
}

// The verdict on a model's ω-score, in plain words.
void PrintBiasVerdict(const char* command, const OmegaScoreSummary& score) {
  if (const auto warning = OmegaBiasWarning(score, {})) {
    std::printf("remps %s: WARNING: %s\n", command, warning->c_str());
  } else {
    std::printf(
        "remps %s: the omega-score is within %.0f standard errors of 0 in "
        "every dimension: no significant bias in omega\n",
        command, kOmegaBiasStandardErrors);
  }
}

}  // namespace

int FitCommand(const std::vector<std::string>& args) {
  CLI::App app("Fits a diagonal Gaussian MLP transition model to recordings.",
               "remps fit");
  ConfigureApp(app);
  FitOptions options;
  std::vector<std::string> data;
  std::string out_path, hidden_text = "32", input_text = "auto";
  app.add_option("DATA", data, "recordings: files, or directories of *.rec")
      ->required();
  app.add_option("--out", out_path, "the model file to write")->required();
  app.add_option("--hidden", hidden_text,
                 "hidden layer widths (W,W,...) or none");
  app.add_option("--epochs", options.epochs, "training epochs")
      ->check(CLI::Range(1, 100'000));
  app.add_option("--batch-size", options.batch_size, "minibatch size")
      ->check(CLI::Range(1, 1 << 20));
  app.add_option("--learning-rate", options.learning_rate, "Adam's step size")
      ->check(CLI::Range(1e-9, 10.0));
  app.add_option("--held-out", options.held_out_fraction,
                 "fraction of episodes held out for early stopping")
      ->check(CLI::Range(1e-6, 0.999));
  app.add_option("--seed", options.seed, "seed of the split and the fit");
  app.add_option("--input", input_text,
                 "model input: auto, force or state-action-configuration");
  if (const auto exit = Parse(app, args)) return *exit;
  const auto hidden = ParseHidden(hidden_text);
  if (!hidden) return Fail("fit", hidden.error(), 2);
  // A model that cannot be written is found out before the training.
  const fs::path out = out_path;
  if (!out.parent_path().empty() && !fs::is_directory(out.parent_path())) {
    std::fprintf(stderr, "remps fit: --out: directory '%s' does not exist\n",
                 out.parent_path().c_str());
    return 2;
  }
  const auto loaded = LoadRecordings(data);
  if (!loaded) return Fail("fit", loaded.error(), 2);
  const auto input = ParseInput(input_text, loaded->environment);
  if (!input) return Fail("fit", input.error(), 2);
  std::printf("remps fit: %zu transitions of %s from %zu files\n",
              loaded->data.size(), loaded->environment.c_str(),
              loaded->files.size());
  std::fflush(stdout);
  options.input = *input;
  options.hidden = *hidden;
  options.progress = [](const FitProgress& p) {
    std::printf("epoch %4d/%d  train log-likelihood %10.4f  held-out %10.4f\n",
                p.epoch, p.epochs, p.train_log_likelihood,
                p.held_out_log_likelihood);
    std::fflush(stdout);
  };
  const auto fitted = FitGaussianMlpModel(loaded->data, options);
  if (!fitted) return Fail("fit", fitted.error(), 1);
  const Status saved = fitted->model.Save(out);
  if (!saved) return Fail("fit", saved.error(), 1);
  std::printf(
      "remps fit: held-out log-likelihood %.4f nats per transition (%zu "
      "transitions; train %.4f on %zu; best epoch %d); model written to %s\n",
      fitted->stats.held_out_log_likelihood, fitted->stats.held_out_transitions,
      fitted->stats.train_log_likelihood, fitted->stats.train_transitions,
      fitted->stats.best_epoch, out.c_str());
  // On the recordings it was fitted to: a model biased there is biased.
  const auto score = SummariseOmegaScore(fitted->model, loaded->data);
  if (!score) return Fail("fit", score.error(), 1);
  std::printf("remps fit: mean omega-score d/domega log P per transition");
  PrintScore(*score);
  std::printf(" (0 for an unbiased model)\n");
  PrintBiasVerdict("fit", *score);
  return 0;
}

int EvaluateCommand(const std::vector<std::string>& args) {
  CLI::App app("A fitted model's log-likelihood on recordings.",
               "remps evaluate");
  ConfigureApp(app);
  std::string model_path, exact_config;
  std::vector<std::string> data;
  app.add_option("MODEL", model_path,
                 "a model written by remps fit, or the directory of a run that "
                 "refits its model (the model in force at its checkpoint)")
      ->required();
  app.add_option("DATA", data, "recordings: files, or directories of *.rec")
      ->required();
  app.add_option("--exact", exact_config,
                 "also evaluate this config's exact model");
  if (const auto exit = Parse(app, args)) return *exit;
  const auto model = LoadEvaluatedModel(model_path);
  if (!model) return Fail("evaluate", model.error(), 2);
  const auto loaded = LoadRecordings(data);
  if (!loaded) return Fail("evaluate", loaded.error(), 2);
  const auto ll = MeanLogLikelihood(*model, loaded->data);
  if (!ll) return Fail("evaluate", ll.error(), 2);
  std::printf(
      "model %s: mean log-likelihood %.4f nats per transition over %zu "
      "transitions (held-out at fit time: %.4f)\n",
      model_path.c_str(), *ll, loaded->data.size(),
      model->fit_record().held_out_log_likelihood);
  const auto score = SummariseOmegaScore(*model, loaded->data);
  if (!score) return Fail("evaluate", score.error(), 2);
  std::printf("model: mean omega-score d/domega log P per transition");
  PrintScore(*score);
  std::printf(" (0 for an unbiased model)\n");
  PrintBiasVerdict("evaluate", *score);
  if (!exact_config.empty()) {
    const auto config = LoadConfigWithOverrides(exact_config, {});
    if (!config) return Fail("evaluate", config.error(), 2);
    const auto exact = MakeExactModel(config->environment());
    if (!exact) return Fail("evaluate", exact.error(), 2);
    const auto exact_ll = MeanLogLikelihood(**exact, loaded->data);
    if (!exact_ll) return Fail("evaluate", exact_ll.error(), 2);
    std::printf("exact model: mean log-likelihood %.4f nats per transition\n",
                *exact_ll);
    const auto exact_score = SummariseOmegaScore(**exact, loaded->data);
    if (!exact_score) return Fail("evaluate", exact_score.error(), 2);
    std::printf("exact model: mean omega-score");
    PrintScore(*exact_score);
    std::printf("\n");
  }
  return 0;
}

}  // namespace remps
