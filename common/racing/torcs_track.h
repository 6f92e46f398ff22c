// TORCS's track files (tracks/CATEGORY/NAME/NAME.xml of Debian's torcs-data)
// as tracks of the racing simulator, so that the simulator and real TORCS can
// race the same tracks.
//
// What is read: the main track's width and its segments in order — straights
// (`str`, length `lg`) and turns (`lft`, `rgt`: `radius`, `arc`, `end
// radius`), in the units the file gives (m, ft, km, cm; deg or rad, radians
// without a unit, as TORCS reads them). A turn whose radius changes along it
// (a spiral) is built as TORCS builds it: in its profile's steps (`profil
// steps`, or one per `profil steps length` plus one), circular pieces of one
// length whose radius steps evenly from `radius` to `end radius`, scaled to
// turn by `arc` in all. The tracks then have TORCS's own lap length (forza
// 5784 m). What is ignored: elevation (`z start`/`z end`, profiles), banking,
// per-segment width changes, sides, borders, barriers, surfaces (grip is the
// simulator's own) and pits. The result must close its loop as the
// simulator's own tracks do (within 0.5 m and 0.5°).

#ifndef REMPS_COMMON_RACING_TORCS_TRACK_H_
#define REMPS_COMMON_RACING_TORCS_TRACK_H_

#include <filesystem>
#include <string>

#include "common/base/status.h"
#include "common/racing/track.h"

namespace remps {

// The simulator's track text (track.h's format) for a TORCS track file; fails
// naming the file and the segment that cannot be read.
Result<std::string> TorcsTrackText(const std::filesystem::path& xml);

// TorcsTrackText() parsed.
Result<Track> LoadTorcsTrack(const std::filesystem::path& xml);

// The file of an installed TORCS road track: "torcs:NAME" names
// /usr/share/games/torcs/tracks/road/NAME/NAME.xml, "torcs:CATEGORY/NAME"
// another category.
std::filesystem::path InstalledTorcsTrack(const std::string& spec);

}  // namespace remps

#endif  // REMPS_COMMON_RACING_TORCS_TRACK_H_
