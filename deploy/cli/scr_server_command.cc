#include "deploy/cli/scr_server_command.h"

#include <chrono>
#include <cstdio>

#include "common/base/process.h"
#include "common/cli/command_line.h"
#include "common/racing/track.h"
#include "common/scr/scr_server.h"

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
  CLI::App app(
      "The racing simulator behind TORCS's SCR protocol on "
      "loopback.",
      "remps scr-server");
  ConfigureApp(app);
  uint16_t port = 3001;
  int max_steps = 2500;
  uint64_t seed = 1;
  std::string track_name = "technical", host = ScrServerOptions().host;
  app.add_option("--port", port, "UDP port")->check(CLI::Range(1, 65535));
  app.add_option("--host", host, "address to bind (loopback)");
  app.add_option("--track", track_name, "a shipped track or a track file");
  app.add_option("--max-steps", max_steps, "steps per episode")
      ->check(CLI::Range(1, 1'000'000));
  app.add_option("--seed", seed, "seed of the episodes' starts");
  if (const auto exit = Parse(app, args)) return *exit;
  auto track = LoadTrack(track_name);
  if (!track) return Fail(track.error().message());
  ScrServerOptions options{
      .port = port,
      .track = std::make_shared<const Track>(std::move(*track)),
      .params = {.max_steps = max_steps},
      .seed = seed};
  options.host = host;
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
                 served.error().message().c_str());
    return 1;
  }
  return 0;
}

}  // namespace remps
