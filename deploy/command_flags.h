// Flag parsing shared by the launcher's smaller commands: `--name value` or
// `--name=value` for the valued flags a command declares (the last one given
// wins, except for the repeatable ones, which accumulate), everything else
// positional. Unknown flags are errors that list the known ones.

#ifndef REMPS_DEPLOY_COMMAND_FLAGS_H_
#define REMPS_DEPLOY_COMMAND_FLAGS_H_

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "common/base/status.h"

namespace remps {

struct CommandFlags {
  std::vector<std::string> positional;
  std::map<std::string, std::string> values;                 // by flag name
  std::map<std::string, std::vector<std::string>> repeated;  // by flag name

  bool has(const std::string& flag) const { return values.count(flag) > 0; }
  // The flag's value as an integer in [min, max], or `fallback` if absent.
  Result<uint64_t> Count(const std::string& flag, uint64_t fallback,
                         uint64_t min, uint64_t max) const;
  // The flag's value as a finite number in [min, max], or `fallback`.
  Result<double> Number(const std::string& flag, double fallback, double min,
                        double max) const;
};

Result<CommandFlags> ParseCommandFlags(
    const std::vector<std::string>& args, const std::set<std::string>& valued,
    const std::set<std::string>& repeatable = {});

}  // namespace remps

#endif  // REMPS_DEPLOY_COMMAND_FLAGS_H_
