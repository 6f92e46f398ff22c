#include "common/base/process.h"

#include <unistd.h>

#include <csignal>

namespace remps {
namespace {

volatile std::sig_atomic_t shutdown_requested = 0;
volatile std::sig_atomic_t last_signal = 0;
pid_t parent_at_start = 0;

void OnSignal(int signal) {
  last_signal = signal;
  shutdown_requested = 1;
}

}  // namespace

void InstallShutdownHandlers() {
  struct sigaction action {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  parent_at_start = getppid();
}

std::string ShutdownReason() {
  if (parent_at_start > 1 && getppid() != parent_at_start)
    return "its launcher (pid " + std::to_string(parent_at_start) + ") died";
  if (last_signal == SIGINT) return "SIGINT";
  if (last_signal == SIGTERM) return "SIGTERM";
  return "a shutdown request";
}

bool ShutdownRequested() { return shutdown_requested != 0; }

}  // namespace remps
