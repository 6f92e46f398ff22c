// The files of a TORCS 1.3.7 race evaluation (Debian's `torcs`): the robot's
// car setup for a setup ω of the racing task, the race file, and the results
// file TORCS writes. TORCS's files are its XML "params" documents: sections
// nest, and each number is <attnum name=… val=… [min=… max=… unit=…]/>.
//
// The racing task's 7 setup parameters (common/racing/racing_cmdp.h, each in
// [0, 1]) map linearly onto the ranges the robot's own setup file declares
// (min, max), so that ω = 0 and ω = 1 are TORCS's own bounds for that car:
//
//   ω   name                TORCS section / attribute                 berniw 4
//   0   rear_wing           Rear Wing / angle (deg)                   0–18
//   1   front_wing          Front Wing / angle (deg)                  0–12
//   2   brake_repartition   Brake System / front-rear brake repartition 0.3–0.7
//   3   front_antiroll_bar  Front Anti-Roll Bar / spring (lbs/in)     0–5000
//   4   rear_antiroll_bar   Rear Anti-Roll Bar / spring (lbs/in)      0–5000
//   5   front_brake_disk    Front Right and Front Left Brake / disk diameter
//   (mm) 100–380 6   rear_brake_disk     Rear Right and Rear Left Brake / disk
//   diameter (mm)   100–380

#ifndef REMPS_COMMON_TORCS_TORCS_FILES_H_
#define REMPS_COMMON_TORCS_TORCS_FILES_H_

#include <array>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "common/base/status.h"

namespace remps {

inline constexpr int kTorcsSetupDim = 7;

// Where one setup parameter lives in a TORCS car setup (several places for
// the brake disks: one per wheel of the axle).
struct TorcsSetupParameter {
  std::string name;
  std::vector<std::string> sections;
  std::string attribute;
};

// The 7 parameters, in ω's order.
const std::array<TorcsSetupParameter, kTorcsSetupDim>& TorcsSetupParameters();

// A declared range and the value in force, read from a setup file.
struct TorcsRange {
  double min = 0, max = 0, value = 0;
  std::string unit;
};

// The ranges of the 7 parameters declared in `setup_file` (the first place of
// each); fails naming the file and the missing section or attribute.
Result<std::array<TorcsRange, kTorcsSetupDim>> ReadTorcsRanges(
    const std::filesystem::path& setup_file);

// Writes `out`: `setup_file` with the 7 parameters set to min + ω·(max − min).
// Fails for ω of the wrong size or outside [0, 1] (naming the parameter), or
// a file that cannot be read or written. Returns the values written, in
// TORCS's units.
Result<std::array<double, kTorcsSetupDim>> WriteTorcsSetup(
    const std::filesystem::path& setup_file, std::span<const double> omega,
    const std::filesystem::path& out);

struct TorcsRaceSpec {
  std::string track = "forza";
  std::string category = "road";
  int laps = 1;
  std::string robot = "berniw";
  int robot_index = 4;
};

// Writes the race file `out` from TORCS's quick-race template
// (`quickrace_template`, config/raceman/quickrace.xml): one track, `laps`
// laps, one driver (the robot), no human.
Status WriteTorcsRace(const std::filesystem::path& quickrace_template,
                      const TorcsRaceSpec& race,
                      const std::filesystem::path& out);

// What TORCS recorded for the robot.
struct TorcsResult {
  int laps = 0;              // laps completed
  double time_s = 0;         // race time
  double best_lap_s = 0;     // best lap
  double top_speed_mps = 0;  // m/s
  double damage = 0;         // TORCS's damage points ("dammages")
};

// Reads a results file (results/<race>/results-*.xml): the first-ranked
// driver of the race. Fails naming the file and what is missing.
Result<TorcsResult> ReadTorcsResult(const std::filesystem::path& results_file);

}  // namespace remps

#endif  // REMPS_COMMON_TORCS_TORCS_FILES_H_
