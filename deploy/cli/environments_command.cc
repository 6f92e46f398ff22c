#include "deploy/cli/environments_command.h"

#include <cstdio>
#include <sstream>

#include "common/cli/command_line.h"
#include "common/environment_registry/environment_registry.h"

namespace remps {

std::string DescribeEnvironments() {
  std::ostringstream out;
  for (const std::string& name : RegisteredEnvironmentNames()) {
    const EnvironmentRegistration* r = FindRegisteredEnvironment(name);
    out << name << ": " << r->summary << "\n";
    out << "  exact model: " << (r->make_exact_model ? "yes" : "no") << "\n";
    for (const ParameterSpec& p : r->parameters) {
      out << "  param " << p.name << " = " << p.default_value << "  in ["
          << p.low << ", " << p.high << "]" << (p.integer ? ", whole" : "")
          << "  " << p.meaning << "\n";
    }
    for (const OptionSpec& o : r->options) {
      out << "  option " << o.name << " = \"" << o.default_value << "\""
          << (o.required ? " (required)" : "") << "  " << o.meaning << "\n";
    }
  }
  return out.str();
}

int EnvironmentsCommand(const std::vector<std::string>& args) {
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::printf(
        "usage: remps environments\nLists the registered environments, their "
        "parameters and options.\n");
    return kExitOk;
  }
  if (!args.empty()) {
    std::fprintf(stderr, "remps environments: takes no arguments, got '%s'\n",
                 args[0].c_str());
    return kExitUsage;
  }
  std::fputs(DescribeEnvironments().c_str(), stdout);
  return kExitOk;
}

}  // namespace remps
