// Process plumbing shared by the remps executables: a SIGINT/SIGTERM flag that
// long loops poll (so that every process shuts down cleanly, deleting its DDS
// participant and its shared-memory segments). Flags are parsed with CLI11
// (common/cli/command_line.h).

#ifndef REMPS_COMMON_BASE_PROCESS_H_
#define REMPS_COMMON_BASE_PROCESS_H_

#include <string>


namespace remps {

// Installs handlers for SIGINT and SIGTERM that set the flag below, and notes
// the parent process (a launcher whose death ends this process, see
// Spawn()).
void InstallShutdownHandlers();
bool ShutdownRequested();

// Why ShutdownRequested() is true, for a process's last log line: the
// launcher that started it died, or a signal asked it to stop.
std::string ShutdownReason();

}  // namespace remps

#endif  // REMPS_COMMON_BASE_PROCESS_H_
