#include "deploy/monitoring/metrics_endpoint.h"

#include <prometheus/exposer.h>
#include <prometheus/registry.h>

#include <cctype>
#include <charconv>
#include <exception>

namespace remps {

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
  for (const char c : host) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' ||
          c == '-')) {
      return InvalidArgumentError("'" + text + "': '" + host +
                                  "' is not a host name or IPv4 address");
    }
  }
  return host + ":" + std::to_string(value);
}

Result<std::unique_ptr<MetricsEndpoint>> MetricsEndpoint::Start(
    const std::string& address,
    std::shared_ptr<prometheus::Registry> registry) {
  REMPS_ASSIGN_OR_RETURN(const std::string bind, ParseListenAddress(address));
  auto endpoint = std::unique_ptr<MetricsEndpoint>(new MetricsEndpoint());
  try {
    endpoint->exposer_ = std::make_unique<prometheus::Exposer>(bind, 1);
  } catch (const std::exception& e) {
    return MakeError(ErrorCode::kUnavailable,
                     "cannot serve metrics on " + bind + ": " + e.what());
  }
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

MetricsEndpoint::~MetricsEndpoint() = default;

}  // namespace remps
