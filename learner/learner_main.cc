// remps-learner: runs the experiment loop (learner/runner) with the distributed
// sampler: samples come from remps-actor processes, configurations are applied
// by remps-configurator. Started by `remps run --actors N`.
//
//   remps-learner --config FILE --run-id ID --domain D --profiles XML --run-dir
//   DIR [--resume 1] [--profile NAME] [--min-actors N]
// N: the first iteration waits for N actors (default 0: starts with whoever is
// there).

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/base/logging.h"
#include "common/base/process.h"
#include "common/config/experiment_config.h"
#include "learner/dds_sampler.h"
#include "learner/runner/runner.h"

int main(int argc, char** argv) {
  using namespace remps;
  // First of all: a SIGTERM during start-up must still end in a clean shutdown.
  InstallShutdownHandlers();
  const auto flags =
      ParseFlags(argc, argv,
                 {"config", "run-id", "domain", "profiles", "run-dir", "resume",
                  "profile", "min-actors"},
                 {"config", "run-id", "domain", "profiles", "run-dir"});
  if (!flags) {
    std::fprintf(stderr, "remps-learner: %s\n",
                 flags.error().message().c_str());
    return 2;
  }
  const auto domain = FlagAsUnsigned(*flags, "domain");
  const auto config = LoadExperimentConfig(flags->at("config"));
  if (!domain || !config) {
    std::fprintf(stderr, "remps-learner: %s\n",
                 (!domain ? domain.error() : config.error()).message().c_str());
    return 2;
  }
  (void)InitLogging("remps-learner", "info");
  DdsSamplerOptions options{.run_id = flags->at("run-id"),
                            .domain_id = static_cast<uint32_t>(*domain),
                            .profiles = flags->at("profiles"),
                            .max_episodes = EpisodeLimit(*config)};
  if (flags->count("min-actors")) {
    const auto min_actors = FlagAsUnsigned(*flags, "min-actors");
    if (!min_actors || *min_actors > 4096) {
      std::fprintf(stderr,
                   "remps-learner: --min-actors must be in [0, 4096]\n");
      return 2;
    }
    options.min_actors = static_cast<uint32_t>(*min_actors);
  }
  if (flags->count("profile"))
    options.participant_profile = flags->at("profile");
  const auto outcome = RunExperiment(
      *config,
      {.run_dir = flags->at("run-dir"),
       .make_sampler = [&](const ConfMdp& env, const Policy&,
                           uint64_t) -> Result<std::unique_ptr<Sampler>> {
         REMPS_ASSIGN_OR_RETURN(auto sampler,
                                DdsSampler::Create(options, env.spec()));
         return std::unique_ptr<Sampler>(std::move(sampler));
       },
       .resume = flags->count("resume") && flags->at("resume") == "1",
       .progress =
           [](const std::string& line) {
             std::printf("%s\n", line.c_str());
             std::fflush(stdout);
           }});
  // Rejected batches per kind, for operators and the bad-input tests.
  {
    std::ofstream out(std::filesystem::path(flags->at("run-dir")) /
                      "rejected_batches.txt");
    for (const BatchRejection kind : kAllBatchRejections) {
      const auto found = options.rejections->find(kind);
      out << BatchRejectionName(kind) << ": "
          << (found == options.rejections->end() ? 0 : found->second) << "\n";
    }
  }
  if (!outcome) {
    std::fprintf(stderr, "remps-learner: %s\n",
                 outcome.error().ToString().c_str());
    return 1;
  }
  return 0;
}
