// The project's racing simulator (common/racing) behind the SCR protocol
// (scr_protocol.h), on the loopback interface: what ScrEnvironment talks to
// when no patched TORCS is at hand, and what the bridge's tests run against.
// `remps scr-server` is a thin main over it.
//
// Each client address is a car of its own (TORCS serves one per port). An
// identification starts an episode: the setup group configures the car (the
// task's default, 0.5 everywhere, when absent), the seed group seeds the
// start (the server's own counter when absent), and the server answers
// "***identified***" and the first sensors. Each action advances the car one
// 20 ms tick and is answered with the sensors; meta 1 is answered with
// "***restart***". The gear in an action is ignored: the vehicle's gearbox is
// automatic.
//
// Bad input (malformed or oversized datagrams, actions from clients that did
// not identify, range-finder angles other than the task's) is answered with
// nothing, counted, and logged once per kind; it never stops the server.

#ifndef REMPS_COMMON_SCR_SCR_SERVER_H_
#define REMPS_COMMON_SCR_SCR_SERVER_H_

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "common/base/random.h"
#include "common/racing/racing_cmdp.h"
#include "common/racing/track.h"
#include "common/scr/udp_socket.h"

namespace remps {

struct ScrServerOptions {
  std::string host = "127.0.0.1";  // a loopback address
  uint16_t port = 3001;            // 0: any free port (see port())
  std::shared_ptr<const Track> track;
  RacingParams params;
  size_t max_clients = 64;  // the least recently heard is dropped beyond
  uint64_t seed = 1;        // for starts whose client sends no seed
};

struct ScrServerStats {
  uint64_t identifications = 0, steps = 0, restarts = 0, rejected = 0;
};

class ScrServer {
 public:
  static Result<ScrServer> Create(const ScrServerOptions& options);

  uint16_t port() const { return socket_.local().port; }
  const ScrServerStats& stats() const { return stats_; }

  // Handles the datagrams that arrive within `timeout`, at most one.
  Status Poll(std::chrono::milliseconds timeout);
  // Polls until `stop` returns true (checked every 50 ms).
  Status Serve(const std::function<bool()>& stop);
  // Tells every client that the server shuts down.
  void Shutdown();

 private:
  struct Session {
    UdpEndpoint client;
    std::unique_ptr<RacingCmdp> env;
    Rng rng{0};
    uint64_t last_heard = 0;
  };

  ScrServer(const ScrServerOptions& options, UdpSocket socket);
  void Handle(const Datagram& datagram);
  void Identify(const Datagram& datagram);
  void Act(const Datagram& datagram);
  Session* Find(const UdpEndpoint& client);
  Session& FindOrAdd(const UdpEndpoint& client);
  void SendSensors(const Session& session);
  void Send(const UdpEndpoint& to, std::string_view text);
  void Reject(const std::string& kind, const std::string& why);

  ScrServerOptions options_;
  UdpSocket socket_;
  std::vector<Session> sessions_;
  ScrServerStats stats_;
  uint64_t clock_ = 0;  // datagrams handled, to find the least recent client
  std::set<std::string> logged_kinds_;
  std::vector<double> observation_;
};

}  // namespace remps

#endif  // REMPS_COMMON_SCR_SCR_SERVER_H_
