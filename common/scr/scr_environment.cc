#include "common/scr/scr_environment.h"

#include <algorithm>
#include <cmath>

#include "common/scr/scr_protocol.h"

namespace remps {
namespace {

// TORCS leaves gear changes to SCR clients. The project's server ignores the
// gear (its gearbox is automatic); for TORCS this is the shift rule of the
// SCR championship's example driver.
int ShiftedGear(int gear, double rpm) {
  if (gear < 1) return 1;
  if (gear < 6 && rpm >= 9000) return gear + 1;
  if (gear > 1 && rpm <= 3000) return gear - 1;
  return gear;
}

std::string_view Trimmed(std::string_view text) {
  while (!text.empty() &&
         (text.back() == '\0' || text.back() == ' ' || text.back() == '\n'))
    text.remove_suffix(1);
  return text;
}

}  // namespace

Status ScrOptions::Validate() const {
  REMPS_RETURN_IF_ERROR(LoopbackEndpoint(host, port));
  if (port == 0) return InvalidArgumentError("scr: port must be set");
  if (client_id.empty() ||
      !std::all_of(client_id.begin(), client_id.end(),
                   [](unsigned char c) { return std::isalnum(c); })) {
    return InvalidArgumentError("scr: client id '" + client_id +
                                "' must be alphanumeric and not empty");
  }
  if (timeout.count() < 1 || timeout.count() > 60'000) {
    return OutOfRangeError("scr: timeout must be 1 ms to 60 s");
  }
  if (identification_attempts < 1 || identification_attempts > 1000) {
    return OutOfRangeError("scr: identification attempts must be 1 to 1000");
  }
  if (max_steps < 1 || max_steps > 1'000'000) {
    return OutOfRangeError("scr: max_steps must be in [1, 1000000]");
  }
  return OkStatus();
}

Result<std::unique_ptr<ScrEnvironment>> ScrEnvironment::Create(
    const ScrOptions& options) {
  REMPS_RETURN_IF_ERROR(options.Validate());
  REMPS_ASSIGN_OR_RETURN(const UdpEndpoint server,
                         LoopbackEndpoint(options.host, options.port));
  REMPS_ASSIGN_OR_RETURN(
      UdpSocket socket,
      UdpSocket::Bind({.address = server.address, .port = 0}));
  return std::unique_ptr<ScrEnvironment>(
      new ScrEnvironment(options, server, std::move(socket)));
}

ScrEnvironment::ScrEnvironment(const ScrOptions& options,
                               const UdpEndpoint& server,
                               std::optional<UdpSocket> socket)
    : options_(options),
      server_(server),
      socket_(std::move(socket)),
      spec_(RacingSpec(options.max_steps)) {
  spec_.name = "racing over SCR at " + server.ToString();
  omega_.fill(0.5);
}

std::unique_ptr<ConfMdp> ScrEnvironment::Clone() const {
  // A socket of its own, bound at the clone's first Reset(), where a failure
  // can be reported.
  auto clone = std::unique_ptr<ScrEnvironment>(
      new ScrEnvironment(options_, server_, std::nullopt));
  clone->omega_ = omega_;
  return clone;
}

Status ScrEnvironment::EnsureSocket() {
  if (socket_) return OkStatus();
  REMPS_ASSIGN_OR_RETURN(
      UdpSocket socket,
      UdpSocket::Bind({.address = server_.address, .port = 0}));
  socket_.emplace(std::move(socket));
  return OkStatus();
}

Status ScrEnvironment::Configure(std::span<const double> omega) {
  REMPS_RETURN_IF_ERROR(spec_.configuration_space.Validate(omega));
  std::copy(omega.begin(), omega.end(), omega_.begin());
  return OkStatus();
}

Result<std::string> ScrEnvironment::Await(std::string_view waiting_for) {
  const auto deadline = std::chrono::steady_clock::now() + options_.timeout;
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    REMPS_ASSIGN_OR_RETURN(
        std::optional<Datagram> datagram,
        socket_->Receive(std::max(left, std::chrono::milliseconds(0)),
                         kScrMaxMessageBytes));
    if (!datagram) {
      if (std::chrono::steady_clock::now() < deadline) continue;
      return MakeError(ErrorCode::kDeadlineExceeded,
                       "SCR server " + server_.ToString() + " sent no " +
                           std::string(waiting_for) + " within " +
                           std::to_string(options_.timeout.count()) + " ms");
    }
    if (!(datagram->from == server_)) continue;  // not our server's
    const std::string_view text = Trimmed(datagram->payload);
    if (text == kScrShutdown) {
      return MakeError(ErrorCode::kUnavailable,
                       "SCR server " + server_.ToString() + " shut down");
    }
    return std::string(text);
  }
}

Status ScrEnvironment::Identify(uint64_t seed) {
  ScrIdentification id{
      .client_id = options_.client_id, .setup = omega_, .seed = seed};
  const std::string message = FormatIdentification(id);
  for (int attempt = 1; attempt <= options_.identification_attempts;
       ++attempt) {
    REMPS_RETURN_IF_ERROR(socket_->SendTo(server_, message));
    // Replies to an earlier episode may still arrive; only the
    // acknowledgement counts.
    while (true) {
      const Result<std::string> reply = Await("identification reply");
      if (!reply) {
        if (reply.error().code() == ErrorCode::kDeadlineExceeded) break;
        return std::unexpected(reply.error());
      }
      if (*reply == kScrIdentified) return OkStatus();
    }
  }
  return MakeError(ErrorCode::kUnavailable,
                   "SCR server " + server_.ToString() + " did not answer " +
                       std::to_string(options_.identification_attempts) +
                       " identifications (is it running?)");
}

Status ScrEnvironment::Restart() {
  REMPS_RETURN_IF_ERROR(
      socket_->SendTo(server_, FormatAction({.restart = true})));
  while (true) {
    REMPS_ASSIGN_OR_RETURN(const std::string reply,
                           Await("restart acknowledgement"));
    if (reply == kScrRestart) return OkStatus();
  }
}

Status ScrEnvironment::ReadSensors(std::string_view message,
                                   std::span<double> observation) {
  if (message == kScrRestart) {
    return MakeError(ErrorCode::kUnavailable,
                     "SCR server " + server_.ToString() +
                         " restarted the race in the middle of an episode");
  }
  Result<ScrSensors> sensors = ParseSensors(message);
  if (!sensors) {
    return std::unexpected(
        sensors.error().WithContext("from SCR server " + server_.ToString()));
  }
  std::copy(sensors->observation.begin(), sensors->observation.end(),
            observation.begin());
  gear_ = ShiftedGear(sensors->gear, sensors->observation[1]);
  return OkStatus();
}

void ScrEnvironment::Fail(const Error& error, std::span<double> observation) {
  status_ = std::unexpected(error);
  running_ = false;
  in_race_ = false;
  std::fill(observation.begin(), observation.end(), 0.0);
}

void ScrEnvironment::Reset(Rng& rng, std::span<double> observation) {
  status_ = OkStatus();
  running_ = false;
  steps_ = 0;
  gear_ = 1;
  const uint64_t seed = rng();
  Status started = EnsureSocket();
  if (started && in_race_) started = Restart();
  in_race_ = false;
  if (started) started = Identify(seed);
  if (started) {
    Result<std::string> first = Await("first sensors");
    started = first ? ReadSensors(*first, observation)
                    : Status(std::unexpected(first.error()));
  }
  if (!started) return Fail(started.error(), observation);
  in_race_ = true;
  running_ = true;
}

StepOutcome ScrEnvironment::Step(std::span<const double> action, Rng&,
                                 std::span<double> observation) {
  const double pedal = std::clamp(action[0], -1.0, 1.0);
  const double steer = std::clamp(action[1], -1.0, 1.0);
  // accel − brake gives back the pedal exactly.
  const ScrAction command{.accel = std::max(pedal, 0.0),
                          .brake = std::max(-pedal, 0.0),
                          .steer = steer,
                          .gear = gear_};
  Status stepped = socket_->SendTo(server_, FormatAction(command));
  if (stepped) {
    Result<std::string> reply = Await("sensors");
    stepped = reply ? ReadSensors(*reply, observation)
                    : Status(std::unexpected(reply.error()));
  }
  if (!stepped) {
    Fail(stepped.error(), observation);
    return {.reward = 0, .kind = StepKind::kTimeLimit};
  }
  ++steps_;
  const StepOutcome outcome =
      RacingOutcome(observation, steps_, options_.max_steps);
  running_ = outcome.kind == StepKind::kRunning;
  return outcome;
}

}  // namespace remps
