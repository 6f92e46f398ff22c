// The text messages of the SCR (Simulated Car Racing championship) client
// protocol of TORCS, which carries the sensors and actions of the car-setup
// driving task (common/racing/racing_cmdp.h) over UDP. Transport-free: this
// file only formats and parses; scr_environment.h and scr_server.h move the
// bytes.
//
// A message is a sequence of groups "(name v1 v2 …)". The exchange:
//   client → server  "SCR(init a1 … a19)"          identification, with the
//                    range finders' angles in degrees; the project adds
//                    "(setup w1 … w7)" (the normalised car setup, thesis
//                    Table 5.5) and "(seed n)" (the episode's random start),
//                    which a TORCS patched for car setups reads and an
//                    unpatched one ignores
//   server → client  "***identified***", then one sensor message per tick:
//                    "(angle …)(curLapTime …)…(rpm …)(speedX …)…(track 19
//                    values)(trackPos …)(wheelSpinVel 4 values)(z …)"
//   client → server  "(accel a)(brake b)(gear g)(steer s)(clutch c)(focus f)
//                    (meta m)" per tick; meta 1 asks for a restart
//   server → client  "***restart***" (after meta 1) or "***shutdown***"
// Numbers are written with 17 significant digits, so that a value survives
// the text round trip exactly.

#ifndef REMPS_COMMON_SCR_SCR_PROTOCOL_H_
#define REMPS_COMMON_SCR_SCR_PROTOCOL_H_

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "common/base/status.h"
#include "common/racing/racing_cmdp.h"

namespace remps {

// Longest message either side sends or accepts, bytes.
inline constexpr size_t kScrMaxMessageBytes = 4096;

inline constexpr std::string_view kScrIdentified = "***identified***";
inline constexpr std::string_view kScrRestart = "***restart***";
inline constexpr std::string_view kScrShutdown = "***shutdown***";

struct ScrIdentification {
  std::string client_id = "SCR";
  std::array<double, kRangeFinders> range_angles = kRangeFinderAngles;
  std::optional<std::array<double, kRacingSetupDim>> setup;
  std::optional<uint64_t> seed;
};

// One tick of sensors: the 29-D observation of the racing task (its layout)
// and the extra fields TORCS also sends.
struct ScrSensors {
  std::array<double, kRacingStateDim> observation{};
  int gear = 0;
  double current_lap_time = 0;
  double distance_from_start = 0;
  double distance_raced = 0;
};

struct ScrAction {
  double accel = 0, brake = 0, steer = 0, clutch = 0;
  int gear = 1;
  bool restart = false;  // meta 1
};

std::string FormatIdentification(const ScrIdentification& id);
std::string FormatSensors(const ScrSensors& sensors);
std::string FormatAction(const ScrAction& action);

// Each fails, naming the group and what was wrong, on malformed text, missing
// groups, wrong value counts, non-finite numbers or messages longer than
// kScrMaxMessageBytes. Unknown groups are ignored (TORCS versions differ).
// ParseIdentification also fails on a client id that is empty or not
// alphanumeric, and on setup values outside [0, 1].
Result<ScrIdentification> ParseIdentification(std::string_view message);
Result<ScrSensors> ParseSensors(std::string_view message);
Result<ScrAction> ParseAction(std::string_view message);

// True for messages that are identifications (a client id, then "(init").
bool LooksLikeIdentification(std::string_view message);

}  // namespace remps

#endif  // REMPS_COMMON_SCR_SCR_PROTOCOL_H_
