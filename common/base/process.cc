#include "common/base/process.h"

#include <csignal>
#include <stdexcept>

namespace remps {
namespace {

volatile std::sig_atomic_t shutdown_requested = 0;

void OnSignal(int) { shutdown_requested = 1; }

}  // namespace

void InstallShutdownHandlers() {
  struct sigaction action {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool ShutdownRequested() { return shutdown_requested != 0; }

Result<std::map<std::string, std::string>> ParseFlags(
    int argc, char** argv, const std::set<std::string>& allowed,
    const std::set<std::string>& required) {
  std::map<std::string, std::string> flags;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg.rfind("--", 0) != 0) {
      return InvalidArgumentError("unexpected argument '" + arg + "'");
    }
    std::string name = arg.substr(2), value;
    const size_t equals = name.find('=');
    if (equals != std::string::npos) {
      value = name.substr(equals + 1);
      name = name.substr(0, equals);
    } else {
      if (i + 1 >= argc)
        return InvalidArgumentError("--" + name + " needs a value");
      value = argv[++i];
    }
    if (!allowed.count(name))
      return InvalidArgumentError("unknown flag --" + name);
    flags[name] = value;
  }
  for (const std::string& name : required) {
    if (!flags.count(name))
      return InvalidArgumentError("--" + name + " is required");
  }
  return flags;
}

Result<uint64_t> FlagAsUnsigned(const std::map<std::string, std::string>& flags,
                                const std::string& name) {
  const auto found = flags.find(name);
  if (found == flags.end()) return NotFoundError("--" + name + " is not set");
  try {
    size_t used = 0;
    const unsigned long long value = std::stoull(found->second, &used);
    if (used != found->second.size() || found->second.front() == '-') {
      throw std::invalid_argument(found->second);
    }
    return value;
  } catch (const std::exception&) {
    return InvalidArgumentError("--" + name +
                                " expects a non-negative integer, got '" +
                                found->second + "'");
  }
}

}  // namespace remps
