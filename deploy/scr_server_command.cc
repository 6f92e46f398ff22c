#include "deploy/scr_server_command.h"

#include <chrono>
#include <cstdio>

#include "common/base/process.h"
#include "common/racing/track.h"
#include "common/scr/scr_server.h"
#include "deploy/command_flags.h"

namespace remps {
namespace {

int Fail(const std::string& message) {
  std::fprintf(stderr, "remps scr-server: %s\n", message.c_str());
  return 2;
}

void PrintCounts(const ScrServerStats& s) {
  std::printf(
      "scr-server: %llu episodes started, %llu steps, %llu restarts, %llu "
      "rejected datagrams\n",
      static_cast<unsigned long long>(s.identifications),
      static_cast<unsigned long long>(s.steps),
      static_cast<unsigned long long>(s.restarts),
      static_cast<unsigned long long>(s.rejected));
  std::fflush(stdout);
}

}  // namespace

int ScrServerCommand(const std::vector<std::string>& args) {
  const auto flags = ParseCommandFlags(
      args, {"--port", "--host", "--track", "--max-steps", "--seed"});
  if (!flags) return Fail(flags.error().message());
  if (!flags->positional.empty())
    return Fail("unexpected argument '" + flags->positional[0] + "'");
  const auto port = flags->Count("--port", 3001, 1, 65535);
  const auto max_steps = flags->Count("--max-steps", 2500, 1, 1'000'000);
  const auto seed = flags->Count("--seed", 1, 0, UINT64_MAX);
  if (!port) return Fail(port.error().message());
  if (!max_steps) return Fail(max_steps.error().message());
  if (!seed) return Fail(seed.error().message());
  auto track = LoadTrack(flags->has("--track") ? flags->values.at("--track")
                                               : "technical");
  if (!track) return Fail(track.error().message());
  ScrServerOptions options{
      .port = static_cast<uint16_t>(*port),
      .track = std::make_shared<const Track>(std::move(*track)),
      .params = {.max_steps = static_cast<int>(*max_steps)},
      .seed = *seed};
  if (flags->has("--host")) options.host = flags->values.at("--host");
  auto server = ScrServer::Create(options);
  if (!server) return Fail(server.error().message());
  InstallShutdownHandlers();
  std::printf(
      "scr-server: serving the racing simulator on %s:%u (SCR protocol)\n",
      options.host.c_str(), static_cast<unsigned>(server->port()));
  std::fflush(stdout);
  auto next_report =
      std::chrono::steady_clock::now() + std::chrono::seconds(10);
  const Status served = server->Serve([&] {
    if (std::chrono::steady_clock::now() >= next_report) {
      PrintCounts(server->stats());
      next_report += std::chrono::seconds(10);
    }
    return ShutdownRequested();
  });
  server->Shutdown();
  PrintCounts(server->stats());
  if (!served) {
    std::fprintf(stderr, "remps scr-server: %s\n",
                 served.error().ToString().c_str());
    return 1;
  }
  return 0;
}

}  // namespace remps
