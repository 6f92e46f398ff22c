#include "common/base/process.h"

#include <csignal>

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

}  // namespace remps
