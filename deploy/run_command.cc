#include "deploy/run_command.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "common/config/experiment_config.h"
#include "common/config/overrides.h"
#include "learner/runner/runner.h"

namespace remps {

Result<RunCommand> ParseRunCommand(const std::vector<std::string>& args) {
  std::string config_path;
  std::vector<std::string> overrides;
  std::string out;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--set" || arg == "--out") {
      if (i + 1 == args.size())
        return InvalidArgumentError(arg + " needs a value");
      (arg == "--set" ? overrides.emplace_back() : out) = args[++i];
    } else if (arg.rfind("--set=", 0) == 0) {
      overrides.push_back(arg.substr(6));
    } else if (arg.rfind("--out=", 0) == 0) {
      out = arg.substr(6);
    } else if (arg.rfind("--", 0) == 0) {
      return InvalidArgumentError("unknown flag '" + arg +
                                  "' (use --set, --out)");
    } else if (config_path.empty()) {
      config_path = arg;
    } else {
      return InvalidArgumentError("unexpected argument '" + arg +
                                  "': one CONFIG only");
    }
  }
  if (config_path.empty()) return InvalidArgumentError("missing CONFIG file");
  std::ifstream in(config_path);
  if (!in) return IoError("cannot open config file '" + config_path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  REMPS_ASSIGN_OR_RETURN(config::ExperimentConfig config,
                         ParseExperimentConfig(text.str(), config_path));
  for (const std::string& assignment : overrides) {
    REMPS_RETURN_IF_ERROR(ApplyOverride(assignment, config));
  }
  const Status valid = ValidateExperimentConfig(config);
  if (!valid) return std::unexpected(valid.error().WithContext(config_path));
  RunCommand command{
      .config = config,
      .run_dir = out.empty() ? std::filesystem::path("runs") / config.name()
                             : std::filesystem::path(out)};
  return command;
}

int ExecuteRunCommand(const RunCommand& command) {
  std::printf("remps run: %s -> %s\n", command.config.name().c_str(),
              command.run_dir.c_str());
  std::fflush(stdout);
  const auto outcome = RunExperiment(
      command.config,
      {.run_dir = command.run_dir, .progress = [](const std::string& line) {
         std::printf("%s\n", line.c_str());
         std::fflush(stdout);
       }});
  if (!outcome) {
    std::fprintf(stderr, "remps run: %s\n", outcome.error().ToString().c_str());
    return 1;
  }
  return 0;
}

}  // namespace remps
