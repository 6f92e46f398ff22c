#include "common/scr/udp_socket.h"

#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>
#include <vector>

namespace remps {
namespace {

sockaddr_in ToSockaddr(const UdpEndpoint& e) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(e.address);
  a.sin_port = htons(e.port);
  return a;
}

bool IsLoopback(uint32_t address) { return (address >> 24) == 127; }

std::unexpected<Error> SystemError(const std::string& what) {
  return MakeError(ErrorCode::kUnavailable, what + ": " + std::strerror(errno));
}

}  // namespace

std::string UdpEndpoint::ToString() const {
  return std::to_string(address >> 24) + "." +
         std::to_string((address >> 16) & 255) + "." +
         std::to_string((address >> 8) & 255) + "." +
         std::to_string(address & 255) + ":" + std::to_string(port);
}

Result<UdpEndpoint> LoopbackEndpoint(std::string_view host, uint16_t port) {
  const std::string name =
      host == "localhost" ? "127.0.0.1" : std::string(host);
  in_addr parsed{};
  if (inet_pton(AF_INET, name.c_str(), &parsed) != 1 ||
      !IsLoopback(ntohl(parsed.s_addr))) {
    return InvalidArgumentError(
        "host '" + std::string(host) +
        "': the SCR bridge talks to loopback addresses (127.x.y.z) only");
  }
  return UdpEndpoint{.address = ntohl(parsed.s_addr), .port = port};
}

Result<UdpSocket> UdpSocket::Bind(const UdpEndpoint& local) {
  if (!IsLoopback(local.address)) {
    return InvalidArgumentError("UDP socket: " + local.ToString() +
                                " is not a loopback address");
  }
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return SystemError("UDP socket");
  const sockaddr_in address = ToSockaddr(local);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) !=
      0) {
    auto error = SystemError("UDP bind to " + local.ToString());
    ::close(fd);
    return error;
  }
  sockaddr_in bound{};
  socklen_t length = sizeof bound;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&bound), &length);
  return UdpSocket(fd,
                   {.address = local.address, .port = ntohs(bound.sin_port)});
}

UdpSocket::UdpSocket(UdpSocket&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), local_(other.local_) {}

UdpSocket& UdpSocket::operator=(UdpSocket&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
    local_ = other.local_;
  }
  return *this;
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

Status UdpSocket::SendTo(const UdpEndpoint& to, std::string_view payload) {
  if (!IsLoopback(to.address)) {
    return InvalidArgumentError("UDP send: " + to.ToString() +
                                " is not a loopback address");
  }
  const sockaddr_in address = ToSockaddr(to);
  const ssize_t sent =
      ::sendto(fd_, payload.data(), payload.size(), 0,
               reinterpret_cast<const sockaddr*>(&address), sizeof address);
  if (sent != static_cast<ssize_t>(payload.size()))
    return SystemError("UDP send to " + to.ToString());
  return OkStatus();
}

Result<std::optional<Datagram>> UdpSocket::Receive(
    std::chrono::milliseconds timeout, size_t max_bytes) {
  pollfd p{.fd = fd_, .events = POLLIN, .revents = 0};
  int ready;
  do {
    ready = ::poll(&p, 1, static_cast<int>(timeout.count()));
  } while (ready < 0 && errno == EINTR);
  if (ready < 0) return SystemError("UDP poll");
  if (ready == 0) return std::nullopt;
  // One byte more than allowed, to tell a too-long datagram from a full one.
  std::vector<char> buffer(max_bytes + 1);
  sockaddr_in from{};
  socklen_t length = sizeof from;
  const ssize_t n = ::recvfrom(fd_, buffer.data(), buffer.size(), MSG_TRUNC,
                               reinterpret_cast<sockaddr*>(&from), &length);
  if (n < 0) {
    // ECONNREFUSED: an earlier datagram found no listener.
    if (errno == ECONNREFUSED) return std::nullopt;
    return SystemError("UDP receive");
  }
  const UdpEndpoint sender{.address = ntohl(from.sin_addr.s_addr),
                           .port = ntohs(from.sin_port)};
  if (static_cast<size_t>(n) > max_bytes) {
    return InvalidArgumentError("UDP datagram of " + std::to_string(n) +
                                " bytes from " + sender.ToString() +
                                "; the limit is " + std::to_string(max_bytes));
  }
  return Datagram{.payload = std::string(buffer.data(), static_cast<size_t>(n)),
                  .from = sender};
}

}  // namespace remps
