#include "deploy/cli/torcs_sweep_command.h"

#include <atomic>
#include <cstdio>
#include <mutex>
#include <thread>

#include "common/base/number_list.h"
#include "common/base/random.h"
#include "common/cli/command_line.h"
#include "common/torcs/torcs_evaluator.h"
#include "deploy/cli/setup_sweep_options.h"

namespace remps {
namespace {

int Fail(const std::string& message) {
  std::fprintf(stderr, "remps torcs-sweep: %s\n", message.c_str());
  return kExitUsage;
}

struct Job {
  std::string kind;  // "sweep" or "random"
  int parameter = -1;
  double value = 0;
  std::vector<double> omega;
};

std::string Quoted(std::string text) {
  for (char& c : text) {
    if (c == '"' || c == '\n') c = c == '"' ? '\'' : ' ';
  }
  return "\"" + text + "\"";
}

}  // namespace

int TorcsSweepCommand(const std::vector<std::string>& args) {
  CLI::App app(
      "Lap times of real TORCS with a built-in robot as the car setup "
      "changes (CSV).",
      "remps torcs-sweep");
  ConfigureApp(app);
  TorcsRaceSpec race;
  std::string values_text = "0,0.25,0.5,0.75,1", omega_text, which = "all";
  int random = 0, jobs = 2, timeout_ms = 30'000;
  uint64_t seed = 1;
  app.add_option("--track", race.track, "a TORCS track (tracks/CATEGORY/NAME)");
  app.add_option("--category", race.category, "road, oval or dirt");
  app.add_option("--robot", race.robot, "a TORCS robot");
  app.add_option("--robot-index", race.robot_index, "the robot's car index")
      ->check(CLI::Range(0, 9));
  app.add_option("--laps", race.laps, "laps per race")
      ->check(CLI::Range(1, 100));
  app.add_option("--parameter", which, "the parameter swept: 0-6 or all");
  app.add_option("--values", values_text, "the values it takes, in [0, 1]");
  app.add_option(
      "--omega", omega_text,
      "the other parameters: 7 numbers in [0, 1] (default 0.5 each)");
  app.add_option("--random", random,
                 "race N setups drawn uniformly instead of the sweep")
      ->check(CLI::Range(0, 100000));
  app.add_option("--seed", seed, "seed of the random setups");
  app.add_option("--jobs", jobs, "races run at once")->check(CLI::Range(1, 64));
  app.add_option("--timeout-ms", timeout_ms, "per race, then it is an error")
      ->check(CLI::Range(100, 3'600'000));
  if (const auto exit = Parse(app, args)) return *exit;

  const auto torcs = TorcsInstallation::Find();
  if (!torcs) return Fail(torcs.error().message());
  if (!torcs->HasTrack(race)) {
    return Fail("TORCS has no " + race.category + " track '" + race.track +
                "'");
  }
  const auto base = ParseBaseSetup(omega_text, kTorcsSetupDim);
  if (!base) return Fail(base.error().message());
  std::vector<Job> work;
  if (random > 0) {
    Rng rng(seed);
    for (int n = 0; n < random; ++n) {
      Job job{.kind = "random", .omega = std::vector<double>(kTorcsSetupDim)};
      for (double& w : job.omega) w = rng.Uniform();
      work.push_back(job);
    }
  } else {
    const auto values = ParseUnitIntervalList("--values", values_text);
    if (!values) return Fail(values.error().message());
    const auto parameters = ParseSweptParameters(which, kTorcsSetupDim);
    if (!parameters) return Fail(parameters.error().message());
    for (const int k : *parameters) {
      for (const double value : *values) {
        Job job{
            .kind = "sweep", .parameter = k, .value = value, .omega = *base};
        job.omega[k] = value;
        work.push_back(job);
      }
    }
  }

  std::vector<Result<TorcsEvaluation>> results(
      work.size(), std::unexpected(Error(ErrorCode::kInternal, "not run")));
  std::atomic<size_t> next{0}, done{0};
  std::mutex progress;
  const TorcsOptions options{.timeout = std::chrono::milliseconds(timeout_ms)};
  const auto worker = [&] {
    for (size_t i; (i = next++) < work.size();) {
      results[i] = EvaluateTorcsSetup(*torcs, race, work[i].omega, options);
      const std::lock_guard lock(progress);
      std::fprintf(
          stderr, "remps torcs-sweep: %zu/%zu %s\n", ++done, work.size(),
          results[i]
              ? (std::to_string(results[i]->result.time_s) + " s").c_str()
              : results[i].error().message().c_str());
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < jobs; ++t) threads.emplace_back(worker);
  for (auto& t : threads) t.join();

  std::printf("kind,parameter,name,value");
  for (int k = 0; k < kTorcsSetupDim; ++k) std::printf(",omega_%d", k);
  std::printf(
      ",completed,time_s,best_lap_s,top_speed_mps,damage,wall_s,error\n");
  int failed = 0;
  for (size_t i = 0; i < work.size(); ++i) {
    const Job& job = work[i];
    std::printf("%s,%d,%s,%.4g", job.kind.c_str(), job.parameter,
                job.parameter >= 0
                    ? TorcsSetupParameters()[job.parameter].name.c_str()
                    : "",
                job.value);
    for (const double w : job.omega) std::printf(",%.6g", w);
    if (results[i]) {
      const TorcsEvaluation& e = *results[i];
      // A race not completed has no time: its fields stay empty. TORCS leaves
      // "best lap time" at 0 in some one-lap races; that is no time either.
      const std::string time =
          e.completed ? std::to_string(e.result.time_s) : "";
      const std::string best = e.completed && e.result.best_lap_s > 0
                                   ? std::to_string(e.result.best_lap_s)
                                   : "";
      std::printf(",%d,%s,%s,%.3f,%.0f,%.3f,\n", e.completed ? 1 : 0,
                  time.c_str(), best.c_str(), e.result.top_speed_mps,
                  e.result.damage, e.wall_s);
    } else {
      ++failed;
      std::printf(",,,,,,,%s\n", Quoted(results[i].error().message()).c_str());
    }
  }
  if (failed > 0) {
    std::fprintf(stderr, "remps torcs-sweep: %d of %zu races failed\n", failed,
                 work.size());
    return 1;
  }
  return kExitOk;
}

}  // namespace remps
