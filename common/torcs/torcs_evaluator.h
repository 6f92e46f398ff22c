// Laps of Debian's TORCS (package `torcs`, 1.3.7) for a setup ω of the racing
// task, driven by one of TORCS's own robots (berniw by default).
//
// Debian's TORCS has no SCR server and no headers, so a car cannot be driven
// step by step from outside; a whole race with a built-in robot can be run, in
// TORCS's command-line mode (`-r RACE`, no display). Each evaluation gets a
// private directory of its own: TORCS's local directory (config, results) and
// a data directory of links to the installed data in which only the robot's
// setup file is this evaluation's. Nothing of the user's ~/.torcs or of the
// installation changes, and evaluations run in parallel.
//
// TORCS's simulation is deterministic for a fixed robot, track and setup: the
// same evaluation gives the same lap to the millisecond.
//
// A TORCS that exits with an error, dies, writes no results, or runs past the
// time limit (a car stuck somewhere never ends its race) is an error naming
// what happened, with the end of TORCS's output; never a made-up time.

#ifndef REMPS_COMMON_TORCS_TORCS_EVALUATOR_H_
#define REMPS_COMMON_TORCS_TORCS_EVALUATOR_H_

#include <chrono>
#include <filesystem>
#include <span>

#include "common/base/status.h"
#include "common/torcs/torcs_files.h"

namespace remps {

struct TorcsInstallation {
  std::filesystem::path data_dir = "/usr/share/games/torcs";
  std::filesystem::path lib_dir = "/usr/lib/x86_64-linux-gnu/torcs";

  // The installation at these paths, checked: torcs-bin, the setup script,
  // the quick-race template. Fails saying to install the `torcs` package.
  static Result<TorcsInstallation> Find(TorcsInstallation where);
  static Result<TorcsInstallation> Find() { return Find(TorcsInstallation{}); }

  std::filesystem::path robot_setup(const TorcsRaceSpec& race) const;
  // Whether the track exists (tracks/CATEGORY/TRACK/TRACK.xml).
  bool HasTrack(const TorcsRaceSpec& race) const;
};

struct TorcsEvaluation {
  TorcsResult result;
  bool completed = false;  // every lap of the race was driven
  std::array<double, kTorcsSetupDim> setup{};  // in TORCS's units
  double wall_s = 0;
};

struct TorcsOptions {
  std::chrono::milliseconds timeout{30'000};
  // Where the private directories go (a fresh one below it per evaluation,
  // removed afterwards); empty: the system's temporary directory.
  std::filesystem::path work_root;
  bool keep_files = false;  // leave the evaluation's directory (debugging)
};

// Races `race` with the robot's setup set to ω (7 values in [0, 1]).
Result<TorcsEvaluation> EvaluateTorcsSetup(const TorcsInstallation& torcs,
                                           const TorcsRaceSpec& race,
                                           std::span<const double> omega,
                                           const TorcsOptions& options = {});

}  // namespace remps

#endif  // REMPS_COMMON_TORCS_TORCS_EVALUATOR_H_
