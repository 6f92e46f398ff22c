// Serves a Prometheus registry over HTTP (GET /metrics) through
// prometheus-cpp's exposer: the exposition format and the HTTP server are the
// library's. Binds to loopback unless the address names another interface.
// Counts the scrapes it serves, so that an exporter can stay until a scrape
// has read its last figures.

#ifndef REMPS_DEPLOY_MONITORING_METRICS_ENDPOINT_H_
#define REMPS_DEPLOY_MONITORING_METRICS_ENDPOINT_H_

#include <cstdint>
#include <memory>
#include <string>

#include "common/base/status.h"

namespace prometheus {
class Exposer;
class Registry;
}  // namespace prometheus

namespace remps {

// "ADDR:PORT" or ":PORT" / "PORT" (loopback); port 0 picks a free one.
// Fails (kInvalidArgument) on anything else.
Result<std::string> ParseListenAddress(const std::string& text);

// Whether an endpoint could listen on `address` now: parsed, resolved, and its
// port free (bound and released at once). Fails like Start() does — before a
// caller writes anything that a failed start would leave half done.
Status CheckCanListen(const std::string& address);

class MetricsEndpoint {
 public:
  // Listens on `address` (ParseListenAddress) and serves `registry`. Fails
  // (kUnavailable) if the address cannot be bound, naming it.
  static Result<std::unique_ptr<MetricsEndpoint>> Start(
      const std::string& address,
      std::shared_ptr<prometheus::Registry> registry);
  ~MetricsEndpoint();

  // The port it listens on (the one picked, for port 0).
  int port() const { return port_; }
  // "http://ADDR:PORT/metrics".
  const std::string& url() const { return url_; }
  // The scrapes begun so far. A scrape is counted before it reads the
  // registry: one counted after an update carries that update. Destroying
  // the endpoint lets a scrape in progress finish its response.
  uint64_t scrapes() const;

 private:
  class ScrapeCounter;
  MetricsEndpoint() = default;
  std::shared_ptr<ScrapeCounter> scrape_counter_;
  std::unique_ptr<prometheus::Exposer> exposer_;
  int port_ = 0;
  std::string url_;
};

}  // namespace remps

#endif  // REMPS_DEPLOY_MONITORING_METRICS_ENDPOINT_H_
