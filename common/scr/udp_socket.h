// A blocking IPv4 datagram socket on the loopback interface, with bounded
// receives: the SCR bridge's transport (scr_environment.h, scr_server.h). Only
// 127.0.0.0/8 addresses are accepted, so the bridge never sends traffic off
// the machine.

#ifndef REMPS_COMMON_SCR_UDP_SOCKET_H_
#define REMPS_COMMON_SCR_UDP_SOCKET_H_

#include <netinet/in.h>

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "common/base/status.h"

namespace remps {

// An IPv4 address and port, in host order.
struct UdpEndpoint {
  uint32_t address = 0;
  uint16_t port = 0;

  bool operator==(const UdpEndpoint&) const = default;
  std::string ToString() const;  // "127.0.0.1:3001"
};

// Resolves "127.0.0.1" or "localhost" (any 127.x.y.z); fails for any other
// host, naming it.
Result<UdpEndpoint> LoopbackEndpoint(std::string_view host, uint16_t port);

struct Datagram {
  std::string payload;
  UdpEndpoint from;
};

class UdpSocket {
 public:
  // Binds to `local` (port 0: an ephemeral port).
  static Result<UdpSocket> Bind(const UdpEndpoint& local);

  UdpSocket(UdpSocket&& other) noexcept;
  UdpSocket& operator=(UdpSocket&& other) noexcept;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;
  ~UdpSocket();

  // The bound address (with the port the kernel chose for port 0).
  const UdpEndpoint& local() const { return local_; }

  Status SendTo(const UdpEndpoint& to, std::string_view payload);

  // Waits at most `timeout` for one datagram; nullopt when none came.
  // Datagrams longer than `max_bytes` are dropped and reported as an error.
  Result<std::optional<Datagram>> Receive(std::chrono::milliseconds timeout,
                                          size_t max_bytes);

 private:
  UdpSocket(int fd, const UdpEndpoint& local) : fd_(fd), local_(local) {}
  int fd_ = -1;
  UdpEndpoint local_;
};

}  // namespace remps

#endif  // REMPS_COMMON_SCR_UDP_SOCKET_H_
