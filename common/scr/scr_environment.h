// The car-setup driving task with its simulation in another process: a
// Conf-MDP that drives a car over the SCR protocol (scr_protocol.h) on the
// loopback interface. The server is TORCS with the SCR patch and the car-setup
// extension, or the project's own simulator (scr_server.h, `remps
// scr-server`). Reward and terminations are the task's (RacingOutcome()),
// computed here from the sensors.
//
// Each episode: identification with the setup ω and a seed drawn from the
// episode's Rng, then one action and one sensor message per 20 ms tick; an
// episode that ends sends a restart request (meta 1) before the next. With the
// project's server an episode is a pure function of (ω, seed, actions); TORCS
// ignores the seed.
//
// Failures are values: a server that does not answer within the timeout (or
// shuts down, or sends something malformed) ends the episode, and status()
// says why (ConfMdp::status()). Clone() opens a new socket, so each clone is
// a separate car for the project's server; TORCS serves one client per port.

#ifndef REMPS_COMMON_SCR_SCR_ENVIRONMENT_H_
#define REMPS_COMMON_SCR_SCR_ENVIRONMENT_H_

#include <array>
#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "common/cmdp/conf_mdp.h"
#include "common/racing/racing_cmdp.h"
#include "common/scr/udp_socket.h"

namespace remps {

struct ScrOptions {
  std::string host = "127.0.0.1";  // a loopback address
  uint16_t port = 3001;            // TORCS's first SCR port
  std::string client_id = "SCR";
  std::chrono::milliseconds timeout{1000};  // per reply
  int identification_attempts = 5;          // identification is resent
  int max_steps = 2500;
  Status Validate() const;
};

class ScrEnvironment final : public ConfMdp {
 public:
  // Validates the options and opens the socket; talks to no one yet.
  static Result<std::unique_ptr<ScrEnvironment>> Create(
      const ScrOptions& options);

  const EnvSpec& spec() const override { return spec_; }
  Status Configure(std::span<const double> omega) override;
  std::span<const double> configuration() const override { return omega_; }
  void Reset(Rng& rng, std::span<double> observation) override;
  StepOutcome Step(std::span<const double> action, Rng& rng,
                   std::span<double> observation) override;
  bool episode_running() const override { return running_; }
  std::unique_ptr<ConfMdp> Clone() const override;
  Status status() const override { return status_; }

  const UdpEndpoint& server() const { return server_; }

 private:
  ScrEnvironment(const ScrOptions& options, const UdpEndpoint& server,
                 std::optional<UdpSocket> socket);
  // Binds the socket if this is a clone that has none yet.
  Status EnsureSocket();
  Status Identify(uint64_t seed);
  Status Restart();
  // The next message from the server within the timeout.
  Result<std::string> Await(std::string_view waiting_for);
  Status ReadSensors(std::string_view message, std::span<double> observation);
  void Fail(const Error& error, std::span<double> observation);

  ScrOptions options_;
  UdpEndpoint server_;
  std::optional<UdpSocket> socket_;  // bound on first use in clones
  EnvSpec spec_;
  std::array<double, kRacingSetupDim> omega_{};
  int steps_ = 0;
  int gear_ = 1;
  bool running_ = false;
  bool in_race_ = false;  // identified, and no restart asked for since
  Status status_;
};

}  // namespace remps

#endif  // REMPS_COMMON_SCR_SCR_ENVIRONMENT_H_
