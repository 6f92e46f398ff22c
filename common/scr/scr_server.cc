#include "common/scr/scr_server.h"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "common/base/check.h"
#include "common/scr/scr_protocol.h"

namespace remps {

Result<ScrServer> ScrServer::Create(const ScrServerOptions& options) {
  if (!options.track) return InvalidArgumentError("scr server: no track");
  if (options.max_clients < 1)
    return InvalidArgumentError("scr server: max_clients must be at least 1");
  REMPS_RETURN_IF_ERROR(options.params.Validate());
  REMPS_ASSIGN_OR_RETURN(const UdpEndpoint local,
                         LoopbackEndpoint(options.host, options.port));
  REMPS_ASSIGN_OR_RETURN(UdpSocket socket, UdpSocket::Bind(local));
  return ScrServer(options, std::move(socket));
}

ScrServer::ScrServer(const ScrServerOptions& options, UdpSocket socket)
    : options_(options),
      socket_(std::move(socket)),
      observation_(kRacingStateDim) {}

Status ScrServer::Poll(std::chrono::milliseconds timeout) {
  Result<std::optional<Datagram>> datagram =
      socket_.Receive(timeout, kScrMaxMessageBytes);
  if (!datagram) {
    // An oversized datagram is bad input, not a broken socket.
    if (datagram.error().code() == ErrorCode::kInvalidArgument) {
      Reject("oversized datagram", datagram.error().message());
      return OkStatus();
    }
    return std::unexpected(datagram.error());
  }
  if (*datagram) Handle(**datagram);
  return OkStatus();
}

Status ScrServer::Serve(const std::function<bool()>& stop) {
  while (!stop()) REMPS_RETURN_IF_ERROR(Poll(std::chrono::milliseconds(50)));
  return OkStatus();
}

void ScrServer::Shutdown() {
  for (const Session& s : sessions_) Send(s.client, kScrShutdown);
  sessions_.clear();
}

void ScrServer::Handle(const Datagram& datagram) {
  ++clock_;
  if (LooksLikeIdentification(datagram.payload))
    Identify(datagram);
  else
    Act(datagram);
}

void ScrServer::Identify(const Datagram& datagram) {
  Result<ScrIdentification> id = ParseIdentification(datagram.payload);
  if (!id) return Reject("bad identification", id.error().message());
  if (id->range_angles != kRangeFinderAngles) {
    return Reject("range-finder angles",
                  "client " + datagram.from.ToString() +
                      " asked for range-finder angles other than the task's "
                      "fixed -90, -75, …, 90 degrees");
  }
  Session& session = FindOrAdd(datagram.from);
  const std::vector<double> setup =
      id->setup ? std::vector<double>(id->setup->begin(), id->setup->end())
                : session.env->spec().configuration_space.default_value;
  REMPS_CHECK(session.env->Configure(setup).has_value());  // parsed in [0, 1]
  session.rng.Seed(id->seed
                       ? *id->seed
                       : DeriveSeed(options_.seed, {stats_.identifications}));
  session.env->Reset(session.rng, observation_);
  ++stats_.identifications;
  Send(session.client, kScrIdentified);
  SendSensors(session);
}

void ScrServer::Act(const Datagram& datagram) {
  Result<ScrAction> action = ParseAction(datagram.payload);
  if (!action) return Reject("bad action", action.error().message());
  Session* session = Find(datagram.from);
  if (session == nullptr) {
    return Reject("unidentified client", "an action from " +
                                             datagram.from.ToString() +
                                             ", which has not identified");
  }
  if (action->restart || !session->env->episode_running()) {
    // TORCS ends the race on meta 1; an action after the episode's end gets
    // the same answer, so the client knows to identify again.
    ++stats_.restarts;
    return Send(session->client, kScrRestart);
  }
  const double pedal =
      std::clamp(action->accel, 0.0, 1.0) - std::clamp(action->brake, 0.0, 1.0);
  const double controls[2] = {pedal, std::clamp(action->steer, -1.0, 1.0)};
  session->env->Step(controls, session->rng, observation_);
  ++stats_.steps;
  SendSensors(*session);
}

ScrServer::Session* ScrServer::Find(const UdpEndpoint& client) {
  for (Session& s : sessions_) {
    if (s.client == client) {
      s.last_heard = clock_;
      return &s;
    }
  }
  return nullptr;
}

ScrServer::Session& ScrServer::FindOrAdd(const UdpEndpoint& client) {
  if (Session* found = Find(client)) return *found;
  if (sessions_.size() >= options_.max_clients) {
    const auto oldest =
        std::min_element(sessions_.begin(), sessions_.end(),
                         [](const Session& a, const Session& b) {
                           return a.last_heard < b.last_heard;
                         });
    spdlog::info("scr server: dropping client {} (the least recently heard)",
                 oldest->client.ToString());
    sessions_.erase(oldest);
  }
  auto env = RacingCmdp::Create(options_.track, options_.params);
  REMPS_CHECK(env.has_value());  // the options were validated in Create()
  sessions_.push_back(
      {.client = client, .env = std::move(*env), .last_heard = clock_});
  return sessions_.back();
}

void ScrServer::SendSensors(const Session& session) {
  const RacingCmdp& env = *session.env;
  ScrSensors sensors{.gear = env.vehicle().state().gear,
                     .current_lap_time = 0.02 * env.steps(),
                     .distance_from_start = env.track_point().distance,
                     .distance_raced = env.progress()};
  std::copy(observation_.begin(), observation_.end(),
            sensors.observation.begin());
  Send(session.client, FormatSensors(sensors));
}

void ScrServer::Send(const UdpEndpoint& to, std::string_view text) {
  // A client that went away is not the server's failure.
  if (const Status sent = socket_.SendTo(to, text); !sent)
    Reject("send failed", sent.error().message());
}

void ScrServer::Reject(const std::string& kind, const std::string& why) {
  ++stats_.rejected;
  if (logged_kinds_.insert(kind).second) {
    spdlog::warn("scr server: {} ({}); further ones are counted, not logged",
                 kind, why);
  }
}

}  // namespace remps
