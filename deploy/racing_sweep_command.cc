#include "deploy/racing_sweep_command.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/base/number_list.h"
#include "common/racing/driver.h"
#include "deploy/command_flags.h"

namespace remps {
namespace {

Result<std::vector<double>> ParseValues(const std::string& flag,
                                        const std::string& text) {
  auto values = ParseNumberList(text);
  if (!values) {
    return InvalidArgumentError(flag + ": " + values.error().message());
  }
  for (const double value : *values) {
    if (!(value >= 0 && value <= 1)) {
      return InvalidArgumentError(flag + ": " + std::to_string(value) +
                                  " is not in [0, 1]");
    }
  }
  return values;
}

int Fail(const std::string& message) {
  std::fprintf(stderr, "remps racing-sweep: %s\n", message.c_str());
  return 2;
}

}  // namespace

int RacingSweepCommand(const std::vector<std::string>& args) {
  const auto flags = ParseCommandFlags(
      args, {"--track", "--parameter", "--values", "--omega"});
  if (!flags) return Fail(flags.error().message());
  if (!flags->positional.empty()) {
    return Fail("unexpected argument '" + flags->positional[0] + "'");
  }
  const std::string name =
      flags->has("--track") ? flags->values.at("--track") : "technical";
  const auto track = LoadTrack(name);
  if (!track) return Fail(track.error().message());
  const auto values =
      ParseValues("--values", flags->has("--values")
                                  ? flags->values.at("--values")
                                  : "0,0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.8,0.9,1");
  if (!values) return Fail(values.error().message());
  std::vector<double> base(kRacingSetupDim, 0.5);
  if (flags->has("--omega")) {
    const auto omega = ParseValues("--omega", flags->values.at("--omega"));
    if (!omega) return Fail(omega.error().message());
    if (omega->size() != kRacingSetupDim) return Fail("--omega needs 7 values");
    base = *omega;
  }
  std::vector<int> parameters;
  const std::string which =
      flags->has("--parameter") ? flags->values.at("--parameter") : "all";
  if (which == "all") {
    for (int k = 0; k < kRacingSetupDim; ++k) parameters.push_back(k);
  } else if (which.size() == 1 && which[0] >= '0' && which[0] <= '6') {
    parameters.push_back(which[0] - '0');
  } else {
    return Fail("--parameter expects 0–6 or all, got '" + which + "'");
  }
  auto probe = RacingCmdp::Create(std::make_shared<const Track>(*track), {});
  if (!probe) return Fail(probe.error().message());
  const auto& names = (*probe)->spec().configuration_space.names;
  std::printf("parameter,name,value,completed,lap_time_s,grip\n");
  for (const int k : parameters) {
    for (const double value : *values) {
      std::vector<double> omega = base;
      omega[k] = value;
      const auto lap = BestLap(*track, omega);
      if (!lap) {
        std::fprintf(stderr, "remps racing-sweep: %s\n",
                     lap.error().message().c_str());
        return 1;
      }
      std::printf("%d,%s,%.3g,%d,", k, names[k].c_str(), value,
                  lap->completed ? 1 : 0);
      if (lap->completed) {
        std::printf("%.2f,%.1f\n", lap->lap_time_s, lap->grip);
      } else {
        std::printf(",\n");
      }
      std::fflush(stdout);
    }
  }
  return 0;
}

}  // namespace remps
