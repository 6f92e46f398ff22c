#include "learner/refit/online_refit.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "common/base/file_io.h"
#include "common/base/number_list.h"
#include "common/base/random.h"
#include "common/record/recorded_dataset.h"

namespace remps {
namespace {

using Clock = std::chrono::steady_clock;

// Distinguishes the refits' random streams from the samplers'.
constexpr uint64_t kRefitStream = 0x7265666974;  // "refit"

double Since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string Cell(double value) {
  if (!std::isfinite(value)) return "";
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

std::string Header(int configuration_dim) {
  std::string header =
      "refit,after_iteration,window_transitions,initial_transitions,"
      "held_out_transitions,held_out_ll_before,held_out_ll_after,best_epoch";
  for (const char* when : {"before", "after"}) {
    for (int d = 0; d < configuration_dim; ++d) {
      const std::string dim = std::to_string(d);
      header += std::string(",omega_score_") + when + "_" + dim;
      header += std::string(",omega_score_se_") + when + "_" + dim;
    }
  }
  return header + ",fit_s,wait_s";
}

// Keeps model.csv's header and the rows of refits before `refits`: a crash
// between a row and its checkpoint leaves a row the resumed run writes again.
Status KeepRowsBefore(const std::filesystem::path& path, uint32_t refits) {
  std::ifstream in(path);
  if (!in) return OkStatus();  // no refit had finished yet
  std::string kept, line;
  if (std::getline(in, line)) kept = line + "\n";
  while (std::getline(in, line)) {
    const auto refit = ParseUnsigned(line.substr(0, line.find(',')));
    if (refit && *refit < refits) kept += line + "\n";
  }
  return WriteFileAtomically(path, kept);
}

}  // namespace

Result<std::unique_ptr<OnlineRefit>> OnlineRefit::Create(
    const config::ExperimentConfig& config, GaussianMlpModel model,
    std::string environment, const std::filesystem::path& run_dir) {
  const auto& c = config.model().refit();
  Settings settings;
  settings.every = c.has_every() ? c.every() : 10;
  settings.initial_transitions_set = c.has_initial_transitions();
  settings.initial_transitions = c.initial_transitions();
  settings.fit = {
      .epochs = c.has_epochs() ? static_cast<int>(c.epochs()) : 3,
      .batch_size = c.has_batch_size() ? static_cast<int>(c.batch_size()) : 256,
      .learning_rate = c.has_learning_rate() ? c.learning_rate() : 1e-3};
  settings.seed = config.has_seed() ? config.seed() : 1;
  const WindowShape shape{.environment = std::move(environment),
                          .state_dim = model.state_dim(),
                          .action_dim = model.action_dim(),
                          .configuration_dim = model.configuration_dim()};
  ModelDataset initial{.state_dim = shape.state_dim,
                       .action_dim = shape.action_dim,
                       .configuration_dim = shape.configuration_dim};
  if (!c.initial_data().empty()) {
    auto loaded = LoadRecordings(std::vector<std::string>(
        c.initial_data().begin(), c.initial_data().end()));
    if (!loaded) {
      return std::unexpected(
          loaded.error().WithContext("model.refit.initial_data"));
    }
    if (loaded->data.state_dim != shape.state_dim ||
        loaded->data.action_dim != shape.action_dim ||
        loaded->data.configuration_dim != shape.configuration_dim) {
      return InvalidArgumentError(
          "model.refit.initial_data: the recordings' dims differ from the "
          "learned model's");
    }
    initial = std::move(loaded->data);
  }
  const uint64_t capacity =
      c.has_window_transitions() ? c.window_transitions() : 200'000;
  return std::unique_ptr<OnlineRefit>(new OnlineRefit(
      std::move(settings), std::move(model),
      TransitionWindow(run_dir / "model_window", capacity, shape),
      run_dir / "model.csv", std::move(initial)));
}

OnlineRefit::OnlineRefit(Settings settings, GaussianMlpModel model,
                         TransitionWindow window,
                         std::filesystem::path csv_path, ModelDataset initial)
    : settings_(std::move(settings)),
      model_(std::make_shared<ModelInForce>(std::move(model))),
      window_(std::move(window)),
      initial_(std::move(initial)),
      csv_path_(std::move(csv_path)) {}

OnlineRefit::~OnlineRefit() {
  if (running_.valid()) running_.wait();
}

Status OnlineRefit::AddIteration(uint64_t k, std::span<const double> omega,
                                 const TransitionBatch& batch) {
  const Status added = window_.Add(k, omega, batch);
  if (!added) return std::unexpected(added.error().WithContext("model.refit"));
  return OkStatus();
}

ModelDataset OnlineRefit::TrainingSet(ModelDataset older, Rng& rng) const {
  ModelDataset train = std::move(older);
  const size_t available = initial_.size();
  const size_t wanted =
      std::min<size_t>(available, settings_.initial_transitions_set
                                      ? settings_.initial_transitions
                                      : train.size());
  // A partial Fisher–Yates shuffle draws `wanted` rows without replacement.
  std::vector<size_t> rows(available);
  std::iota(rows.begin(), rows.end(), size_t{0});
  const auto slice = [](const std::vector<double>& v, size_t row, int dim) {
    return std::span<const double>(v.data() + row * dim,
                                   static_cast<size_t>(dim));
  };
  for (size_t i = 0; i < wanted; ++i) {
    const size_t j =
        i + std::min(static_cast<size_t>(rng.Uniform() * (available - i)),
                     available - i - 1);
    std::swap(rows[i], rows[j]);
    const size_t r = rows[i];
    train.Append(slice(initial_.states, r, initial_.state_dim),
                 slice(initial_.actions, r, initial_.action_dim),
                 slice(initial_.next_states, r, initial_.state_dim),
                 slice(initial_.omegas, r, initial_.configuration_dim));
  }
  return train;
}

void OnlineRefit::Launch(ModelDataset older, ModelDataset held_out,
                         std::vector<uint64_t> iterations) {
  Rng rng(DeriveSeed(settings_.seed, {kRefitStream, refits_}));
  Outcome job;
  job.refit = refits_;
  job.after_iteration = iterations.back();
  job.window_transitions = older.size();
  ModelDataset train = TrainingSet(std::move(older), rng);
  job.initial_transitions = train.size() - job.window_transitions;
  job.held_out_transitions = held_out.size();
  RefitOptions options = settings_.fit;
  options.seed = rng();
  GaussianMlpModel start = model_->current();
  pending_iterations_ = std::move(iterations);
  running_ =
      std::async(std::launch::async,
                 [job = std::move(job), train = std::move(train),
                  held_out = std::move(held_out), start = std::move(start),
                  options]() mutable -> Result<Outcome> {
                   const auto began = Clock::now();
                   REMPS_ASSIGN_OR_RETURN(job.before,
                                          SummariseOmegaScore(start, held_out));
                   REMPS_ASSIGN_OR_RETURN(
                       RefittedModel fitted,
                       RefitGaussianMlpModel(start, train, held_out, options));
                   REMPS_ASSIGN_OR_RETURN(
                       job.after, SummariseOmegaScore(fitted.model, held_out));
                   job.fitted.emplace(std::move(fitted));
                   job.fit_s = Since(began);
                   return job;
                 });
}

Status OnlineRefit::AfterCheckpoint(uint64_t completed,
                                    uint64_t total_iterations) {
  REMPS_RETURN_IF_ERROR(window_.Prune(pending_iterations_));
  const uint64_t due = completed / settings_.every;
  // The refit is put in force at the step of iteration completed + 1.
  if (completed + 1 >= total_iterations || running_.valid() || due <= refits_ ||
      window_.empty()) {
    return OkStatus();
  }
  Launch(window_.Older(), window_.Newest(), window_.iterations());
  return OkStatus();
}

Status OnlineRefit::BeforeStep(uint64_t k) {
  if (!running_.valid() || k < pending_iterations_.back() + 2)
    return OkStatus();
  const auto began = Clock::now();
  Result<Outcome> outcome = running_.get();
  const double wait_s = Since(began);
  pending_iterations_.clear();
  if (!outcome) {
    return std::unexpected(outcome.error().WithContext(
        "model refit " + std::to_string(refits_) + " (before iteration " +
        std::to_string(k) + ")"));
  }
  model_->Replace(std::move(outcome->fitted->model));
  ++refits_;
  return WriteRow(*outcome, wait_s);
}

Status OnlineRefit::OpenCsv(bool append) {
  const bool exists = std::filesystem::exists(csv_path_);
  csv_.open(csv_path_, append && exists ? std::ios::app : std::ios::trunc);
  if (!csv_) return IoError("cannot open '" + csv_path_.string() + "'");
  if (!(append && exists)) {
    csv_ << Header(model_->configuration_dim()) << "\n" << std::flush;
  }
  return OkStatus();
}

Status OnlineRefit::WriteRow(const Outcome& o, double wait_s) {
  if (!csv_.is_open()) REMPS_RETURN_IF_ERROR(OpenCsv(/*append=*/false));
  std::string line = std::to_string(o.refit);
  line += "," + std::to_string(o.after_iteration);
  line += "," + std::to_string(o.window_transitions);
  line += "," + std::to_string(o.initial_transitions);
  line += "," + std::to_string(o.held_out_transitions);
  line += "," + Cell(o.fitted->stats.start_held_out_log_likelihood);
  line += "," + Cell(o.fitted->stats.held_out_log_likelihood);
  line += "," + std::to_string(o.fitted->stats.best_epoch);
  for (const OmegaScoreSummary* s : {&o.before, &o.after}) {
    for (size_t d = 0; d < s->mean.size(); ++d) {
      line += "," + Cell(s->mean[d]);
      line += "," + Cell(s->standard_error[d]);
    }
  }
  line += "," + Cell(o.fit_s);
  line += "," + Cell(wait_s);
  csv_ << line << "\n" << std::flush;
  if (!csv_) return IoError("cannot write '" + csv_path_.string() + "'");
  return OkStatus();
}

void OnlineRefit::SaveState(state::Checkpoint& checkpoint) const {
  auto* saved = checkpoint.mutable_model_refit();
  *saved->mutable_model() = model_->current().ToProto();
  saved->set_refits(refits_);
  for (uint64_t k : window_.iterations()) saved->add_window_iterations(k);
  for (uint64_t k : pending_iterations_) saved->add_pending_iterations(k);
}

Status OnlineRefit::Restore(const state::Checkpoint& checkpoint) {
  if (!checkpoint.has_model_refit()) {
    return InvalidArgumentError(
        "the checkpoint holds no model refit state (was the run started "
        "without model.refit?)");
  }
  const auto& saved = checkpoint.model_refit();
  REMPS_ASSIGN_OR_RETURN(GaussianMlpModel model,
                         GaussianMlpModel::FromProto(saved.model()));
  const std::vector<uint64_t> iterations(saved.window_iterations().begin(),
                                         saved.window_iterations().end());
  REMPS_RETURN_IF_ERROR(window_.Restore(iterations));
  model_->Replace(std::move(model));
  refits_ = saved.refits();
  REMPS_RETURN_IF_ERROR(KeepRowsBefore(csv_path_, refits_));
  REMPS_RETURN_IF_ERROR(OpenCsv(/*append=*/true));
  if (saved.pending_iterations().empty()) return OkStatus();
  // The refit that was running when the run stopped starts again on the data
  // it was given.
  std::vector<uint64_t> pending(saved.pending_iterations().begin(),
                                saved.pending_iterations().end());
  ModelDataset older{.state_dim = model_->state_dim(),
                     .action_dim = model_->action_dim(),
                     .configuration_dim = model_->configuration_dim()};
  for (size_t i = 0; i + 1 < pending.size(); ++i) {
    REMPS_ASSIGN_OR_RETURN(const ModelDataset part,
                           window_.ReadRecording(pending[i]));
    older.Extend(part);
  }
  REMPS_ASSIGN_OR_RETURN(ModelDataset newest,
                         window_.ReadRecording(pending.back()));
  Launch(std::move(older), std::move(newest), std::move(pending));
  return OkStatus();
}

}  // namespace remps
