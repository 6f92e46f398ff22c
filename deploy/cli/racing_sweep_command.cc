#include "deploy/cli/racing_sweep_command.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/base/number_list.h"
#include "common/cli/command_line.h"
#include "common/racing/driver.h"
#include "deploy/cli/setup_sweep_options.h"

namespace remps {
namespace {

int Fail(const std::string& message) {
  std::fprintf(stderr, "remps racing-sweep: %s\n", message.c_str());
  return 2;
}

}  // namespace

int RacingSweepCommand(const std::vector<std::string>& args) {
  CLI::App app(
      "Lap times of a reference driver as the car setup changes "
      "(CSV).",
      "remps racing-sweep");
  ConfigureApp(app);
  std::string track_name = "technical",
              values_text = "0,0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.8,0.9,1",
              omega_text, which = "all";
  app.add_option("--track", track_name, "a shipped track or a track file");
  app.add_option("--parameter", which, "the setup parameter swept: 0-6 or all");
  app.add_option("--values", values_text, "the values it takes, in [0, 1]");
  app.add_option("--omega", omega_text,
                 "the other parameters' values: 7 numbers (default 0.5 each)");
  double grip_step = 0.1;
  app.add_option("--grip-step", grip_step,
                 "the step between the driver's grip levels, g")
      ->check(CLI::Range(0.001, 1.8));
  std::string line_name = "racing";
  app.add_option("--line", line_name,
                 "the driver's line: racing (planned within the road, speeds "
                 "from the car's grip and downforce) or centreline")
      ->check(CLI::IsMember({"racing", "centreline"}));
  std::string aero = "task";
  app.add_option("--aero", aero,
                 "the car's aerodynamics: task (the racing task's car) or "
                 "torcs (TORCS's car2-trb1: a body downforce, weaker wings)")
      ->check(CLI::IsMember({"task", "torcs"}));
  std::string ranges = "task";
  app.add_option("--ranges", ranges,
                 "how ω maps onto the setup: task (the racing task's ranges) "
                 "or torcs (TORCS's berniw 4 ranges for the brake repartition, "
                 "0.3-0.7, and the disks, 0.10-0.38 m)")
      ->check(CLI::IsMember({"task", "torcs"}));
  if (const auto exit = Parse(app, args)) return *exit;
  const LapSearch search{
      .grip_step = grip_step,
      .line = line_name == "racing" ? DriverLine::kRacingLine
                                    : DriverLine::kCentreline,
      .car = aero == "torcs" ? TorcsAeroConstants() : VehicleConstants{},
      .ranges = ranges == "torcs" ? kTorcsSetupRanges : kTaskSetupRanges};
  const auto track = LoadTrack(track_name);
  if (!track) return Fail(track.error().message());
  const auto values = ParseUnitIntervalList("--values", values_text);
  if (!values) return Fail(values.error().message());
  const auto base = ParseBaseSetup(omega_text, kRacingSetupDim);
  if (!base) return Fail(base.error().message());
  const auto parameters = ParseSweptParameters(which, kRacingSetupDim);
  if (!parameters) return Fail(parameters.error().message());
  auto probe = RacingCmdp::Create(std::make_shared<const Track>(*track), {});
  if (!probe) return Fail(probe.error().message());
  const auto& names = (*probe)->spec().configuration_space.names;
  std::printf("parameter,name,value,completed,lap_time_s,grip\n");
  for (const int k : *parameters) {
    for (const double value : *values) {
      std::vector<double> omega = *base;
      omega[k] = value;
      const auto lap = BestLap(*track, omega, search);
      if (!lap) {
        std::fprintf(stderr, "remps racing-sweep: %s\n",
                     lap.error().message().c_str());
        return 1;
      }
      std::printf("%d,%s,%.3g,%d,", k, names[k].c_str(), value,
                  lap->completed ? 1 : 0);
      if (lap->completed) {
        std::printf("%.2f,%.3g\n", lap->lap_time_s, lap->grip);
      } else {
        std::printf(",\n");
      }
      std::fflush(stdout);
    }
  }
  return 0;
}

}  // namespace remps
