#include "deploy/command_flags.h"

#include <cmath>

namespace remps {

Result<CommandFlags> ParseCommandFlags(
    const std::vector<std::string>& args, const std::set<std::string>& valued,
    const std::set<std::string>& repeatable) {
  CommandFlags flags;
  for (size_t i = 0; i < args.size(); ++i) {
    std::string arg = args[i], value;
    if (arg.rfind("--", 0) != 0) {
      flags.positional.push_back(arg);
      continue;
    }
    const size_t equals = arg.find('=');
    const bool inline_value = equals != std::string::npos;
    if (inline_value) {
      value = arg.substr(equals + 1);
      arg = arg.substr(0, equals);
    }
    if (!valued.count(arg) && !repeatable.count(arg)) {
      std::string known;
      for (const auto* set : {&valued, &repeatable})
        for (const std::string& name : *set)
          known += (known.empty() ? "" : ", ") + name;
      return InvalidArgumentError("unknown flag '" + arg +
                                  "' (known: " + known + ")");
    }
    if (!inline_value) {
      if (i + 1 == args.size())
        return InvalidArgumentError(arg + " needs a value");
      value = args[++i];
    }
    if (repeatable.count(arg)) {
      flags.repeated[arg].push_back(value);
    } else {
      flags.values[arg] = value;
    }
  }
  return flags;
}

Result<uint64_t> CommandFlags::Count(const std::string& flag, uint64_t fallback,
                                     uint64_t min, uint64_t max) const {
  const auto found = values.find(flag);
  if (found == values.end()) return fallback;
  const std::string& text = found->second;
  try {
    size_t used = 0;
    const unsigned long long value = std::stoull(text, &used);
    if (used == text.size() && !text.empty() && text.front() != '-' &&
        value >= min && value <= max) {
      return value;
    }
  } catch (const std::exception&) {
  }
  return InvalidArgumentError(flag + " expects an integer in [" +
                              std::to_string(min) + ", " + std::to_string(max) +
                              "], got '" + text + "'");
}

Result<double> CommandFlags::Number(const std::string& flag, double fallback,
                                    double min, double max) const {
  const auto found = values.find(flag);
  if (found == values.end()) return fallback;
  const std::string& text = found->second;
  try {
    size_t used = 0;
    const double value = std::stod(text, &used);
    if (used == text.size() && std::isfinite(value) && value >= min &&
        value <= max) {
      return value;
    }
  } catch (const std::exception&) {
  }
  return InvalidArgumentError(flag + " expects a number in [" +
                              std::to_string(min) + ", " + std::to_string(max) +
                              "], got '" + text + "'");
}

}  // namespace remps
