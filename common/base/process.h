// Process plumbing shared by the remps executables: a SIGINT/SIGTERM flag that
// long loops poll (so that every process shuts down cleanly, deleting its DDS
// participant and its shared-memory segments), and `--name value` flag parsing
// whose errors name the flag.

#ifndef REMPS_COMMON_BASE_PROCESS_H_
#define REMPS_COMMON_BASE_PROCESS_H_

#include <map>
#include <set>
#include <string>

#include "common/base/status.h"

namespace remps {

// Installs handlers for SIGINT and SIGTERM that set the flag below.
void InstallShutdownHandlers();
bool ShutdownRequested();

// Parses "--name value" pairs (and "--name=value"); every name must be in
// `allowed`, every name in `required` present.
Result<std::map<std::string, std::string>> ParseFlags(
    int argc, char** argv, const std::set<std::string>& allowed,
    const std::set<std::string>& required);

// The value of a flag as an unsigned integer, naming the flag on error.
Result<uint64_t> FlagAsUnsigned(const std::map<std::string, std::string>& flags,
                                const std::string& name);

}  // namespace remps

#endif  // REMPS_COMMON_BASE_PROCESS_H_
