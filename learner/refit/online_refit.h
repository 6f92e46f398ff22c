// Online refitting of a run's learned model (config model.refit,
// docs/algorithms.md). The samples the learner already receives go into a
// window of recent iterations (learner/refit/transition_window.h). After every
// `every`-th iteration a refit trains the model further in a background
// thread, warm-started (common/model/model_fitting.h RefitGaussianMlpModel),
// on the window's older iterations plus fresh draws from the initial data
// set, and evaluates it on the newest iteration, which it holds out. A refit
// started after iteration k runs through the whole of iteration k+1 (its
// sampling and its step, which still project with the model before it) and
// is put in force before the step of iteration k+2, so on a machine with a
// core to spare it costs no wall time.
//
// Every refit is a row of RUN_DIR/model.csv:
//   refit, after_iteration, window_transitions, initial_transitions,
//   held_out_transitions, held_out_ll_before, held_out_ll_after, best_epoch,
//   omega_score_before_<d>, omega_score_se_before_<d>, omega_score_after_<d>,
//   omega_score_se_after_<d> (per configuration dimension), fit_s, wait_s
// where "before" is the model in force and "after" the refitted one, both on
// the held-out iteration; fit_s is the refit's own time and wait_s how long
// the step waited for it.
//
// Exactness: a refit depends only on the window, the model it starts from and
// a seed derived from the run's seed and the refit's number, never on timing;
// the checkpoint records the model in force and the window's iterations, and a
// refit that was due when the run stopped is run again on resume.

#ifndef REMPS_LEARNER_REFIT_ONLINE_REFIT_H_
#define REMPS_LEARNER_REFIT_ONLINE_REFIT_H_

#include <filesystem>
#include <fstream>
#include <future>
#include <memory>
#include <optional>
#include <string>

#include "checkpoint.pb.h"
#include "common/base/status.h"
#include "common/model/model_fitting.h"
#include "experiment.pb.h"
#include "learner/refit/model_in_force.h"
#include "learner/refit/transition_window.h"

namespace remps {

class OnlineRefit {
 public:
  // `model` is the loaded learned model; `environment` names the recordings'
  // environment. Loads config.model.refit.initial_data and checks its dims.
  static Result<std::unique_ptr<OnlineRefit>> Create(
      const config::ExperimentConfig& config, GaussianMlpModel model,
      std::string environment, const std::filesystem::path& run_dir);
  ~OnlineRefit();  // waits for a refit still running

  // The model to build the algorithm with; it follows the refits.
  std::shared_ptr<const TransitionModel> model() const { return model_; }
  uint32_t refits() const { return refits_; }

  // Iteration k's samples, drawn under `omega`, join the window.
  Status AddIteration(uint64_t k, std::span<const double> omega,
                      const TransitionBatch& batch);
  // After the checkpoint of `completed` iterations (of `total_iterations`)
  // was written: deletes the recordings no longer needed and starts the refit
  // due now, if any and if an iteration follows that would use it.
  Status AfterCheckpoint(uint64_t completed, uint64_t total_iterations);
  // Before iteration k's step: waits for the refit due to be in force at k,
  // if one is, puts its model in force and writes its model.csv row. Fails if
  // the refit failed.
  Status BeforeStep(uint64_t k);

  void SaveState(state::Checkpoint& checkpoint) const;
  // Restores the model in force and the window from a checkpoint written by
  // SaveState(), trims model.csv to the refits it counts and starts again a
  // refit that was running. Call AfterCheckpoint() next, for one that was due.
  Status Restore(const state::Checkpoint& checkpoint);

 private:
  struct Settings {
    uint32_t every = 10;
    uint64_t initial_transitions = 0;  // 0: as many as the window's older part
    bool initial_transitions_set = false;
    RefitOptions fit;
    uint64_t seed = 1;
  };
  // What a background refit hands back.
  struct Outcome {
    uint32_t refit = 0;
    uint64_t after_iteration = 0;
    size_t window_transitions = 0, initial_transitions = 0,
           held_out_transitions = 0;
    std::optional<RefittedModel> fitted;
    OmegaScoreSummary before, after;
    double fit_s = 0;
  };

  OnlineRefit(Settings settings, GaussianMlpModel model,
              TransitionWindow window, std::filesystem::path csv_path,
              ModelDataset initial);
  Status OpenCsv(bool append);
  // The window's older part plus the draws from the initial data.
  ModelDataset TrainingSet(ModelDataset older, Rng& rng) const;
  // Starts refit number refits_ on `older` and `held_out`, the data of
  // `iterations` (held_out: the last of them).
  void Launch(ModelDataset older, ModelDataset held_out,
              std::vector<uint64_t> iterations);
  Status WriteRow(const Outcome& outcome, double wait_s);

  Settings settings_;
  std::shared_ptr<ModelInForce> model_;
  TransitionWindow window_;
  ModelDataset initial_;
  std::filesystem::path csv_path_;  // model.csv
  std::ofstream csv_;
  uint32_t refits_ = 0;
  std::future<Result<Outcome>> running_;
  std::vector<uint64_t> pending_iterations_;  // the running refit's data
};

}  // namespace remps

#endif  // REMPS_LEARNER_REFIT_ONLINE_REFIT_H_
