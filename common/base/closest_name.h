// "Did you mean …?" for names a user typed: flags, subcommands, config fields.

#ifndef REMPS_COMMON_BASE_CLOSEST_NAME_H_
#define REMPS_COMMON_BASE_CLOSEST_NAME_H_

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace remps {

// The name in `candidates` closest to `given` in edit distance (Levenshtein),
// if it is close enough to be a likely typo: at most 2 edits, or a third of
// the name's length.
std::optional<std::string> ClosestName(
    std::string_view given, const std::vector<std::string>& candidates);

}  // namespace remps

#endif  // REMPS_COMMON_BASE_CLOSEST_NAME_H_
