#include "deploy/monitoring/metrics_endpoint.h"

#include <arpa/inet.h>
#include <netdb.h>
#include <prometheus/collectable.h>
#include <prometheus/exposer.h>
#include <prometheus/metric_family.h>
#include <prometheus/registry.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

namespace remps {

// Adds no metrics; counts the collections the exposer asks for. Registered
// before the registry, so the exposer calls it first in every scrape.
class MetricsEndpoint::ScrapeCounter final : public prometheus::Collectable {
 public:
  std::vector<prometheus::MetricFamily> Collect() const override {
    scrapes_.fetch_add(1, std::memory_order_acq_rel);
    return {};
  }
  uint64_t scrapes() const { return scrapes_.load(std::memory_order_acquire); }

 private:
  mutable std::atomic<uint64_t> scrapes_{0};
};

namespace {

// A client that opens a connection and never finishes its request holds one
// server thread until the read times out (CivetWeb's default: 30 s, one
// thread: every scrape waited behind it). Many threads and a short timeout
// keep a slow or hostile client from delaying the others' scrapes.
constexpr int kServerThreads = 16;
constexpr int kRequestTimeoutMs = 1000;

}  // namespace

Result<std::string> ParseListenAddress(const std::string& text) {
  const size_t colon = text.rfind(':');
  std::string host =
      colon == std::string::npos ? "127.0.0.1" : text.substr(0, colon);
  const std::string port =
      colon == std::string::npos ? text : text.substr(colon + 1);
  if (host.empty()) host = "127.0.0.1";
  unsigned value = 0;
  const auto [end, error] =
      std::from_chars(port.data(), port.data() + port.size(), value);
  if (port.empty() || error != std::errc() ||
      end != port.data() + port.size() || value > 65535) {
    return InvalidArgumentError("'" + text +
                                "' is not ADDR:PORT (a port from 0 to 65535)");
  }
  bool numeric = true;
  for (const char c : host) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' ||
          c == '-')) {
      return InvalidArgumentError("'" + text + "': '" + host +
                                  "' is not a host name or IPv4 address");
    }
    numeric =
        numeric && (std::isdigit(static_cast<unsigned char>(c)) || c == '.');
  }
  // Digits and dots are an IPv4 address or nothing: the server would read
  // 999.1.1.1 as 231.1.1.1.
  in_addr parsed{};
  if (numeric && inet_pton(AF_INET, host.c_str(), &parsed) != 1) {
    return InvalidArgumentError("'" + text + "': '" + host +
                                "' is not an IPv4 address (four numbers from "
                                "0 to 255)");
  }
  return host + ":" + std::to_string(value);
}

Status CheckCanListen(const std::string& address) {
  REMPS_ASSIGN_OR_RETURN(const std::string bind, ParseListenAddress(address));
  const size_t colon = bind.rfind(':');
  const std::string host = bind.substr(0, colon), port = bind.substr(colon + 1);
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE;
  addrinfo* found = nullptr;
  if (getaddrinfo(host.c_str(), port.c_str(), &hints, &found) != 0 ||
      found == nullptr) {
    return MakeError(ErrorCode::kUnavailable,
                     "cannot serve metrics on " + bind + ": '" + host +
                         "' does not resolve to an IPv4 address");
  }
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  const int on = 1;
  if (fd >= 0) setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);
  const bool bound =
      fd >= 0 && ::bind(fd, found->ai_addr, found->ai_addrlen) == 0;
  const int reason = errno;
  if (fd >= 0) close(fd);
  freeaddrinfo(found);
  if (!bound) {
    return MakeError(
        ErrorCode::kUnavailable,
        "cannot serve metrics on " + bind + ": " + std::strerror(reason));
  }
  return OkStatus();
}

Result<std::unique_ptr<MetricsEndpoint>> MetricsEndpoint::Start(
    const std::string& address,
    std::shared_ptr<prometheus::Registry> registry) {
  REMPS_ASSIGN_OR_RETURN(const std::string bind, ParseListenAddress(address));
  auto endpoint = std::unique_ptr<MetricsEndpoint>(new MetricsEndpoint());
  try {
    endpoint->exposer_ =
        std::make_unique<prometheus::Exposer>(std::vector<std::string>{
            "listening_ports", bind, "num_threads",
            std::to_string(kServerThreads), "request_timeout_ms",
            std::to_string(kRequestTimeoutMs)});
  } catch (const std::exception& e) {
    return MakeError(ErrorCode::kUnavailable,
                     "cannot serve metrics on " + bind + ": " + e.what());
  }
  endpoint->scrape_counter_ = std::make_shared<ScrapeCounter>();
  endpoint->exposer_->RegisterCollectable(endpoint->scrape_counter_);
  endpoint->exposer_->RegisterCollectable(registry);
  const std::vector<int> ports = endpoint->exposer_->GetListeningPorts();
  if (ports.empty()) {
    return MakeError(ErrorCode::kUnavailable,
                     "cannot serve metrics on " + bind + ": no port");
  }
  endpoint->port_ = ports.front();
  endpoint->url_ = "http://" + bind.substr(0, bind.rfind(':')) + ":" +
                   std::to_string(endpoint->port_) + "/metrics";
  return endpoint;
}

uint64_t MetricsEndpoint::scrapes() const { return scrape_counter_->scrapes(); }

// The exposer goes first: its server's threads finish their responses while
// the counter is still alive.
MetricsEndpoint::~MetricsEndpoint() { exposer_.reset(); }

}  // namespace remps
