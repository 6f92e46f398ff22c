// The message bus within one process: role cores connected to one
// InProcessNetwork talk as they would over DDS — each Connect() is a
// participant of its own, messages are copied to every matched subscriber, the
// parameter and configuration topics keep their last message for late
// subscribers — with none of the timing of a network. Publishing delivers at
// once, so tests that step the cores in turn from one thread are
// deterministic.
//
// Thread safety: the network, its buses and their endpoints may be used from
// any threads (an endpoint by one at a time). The network must outlive every
// bus connected to it.

#ifndef REMPS_COMMON_TRANSPORT_IN_PROCESS_BUS_H_
#define REMPS_COMMON_TRANSPORT_IN_PROCESS_BUS_H_

#include <atomic>
#include <memory>

#include "common/transport/bus.h"

namespace remps {

class InProcessNetwork {
 public:
  InProcessNetwork();
  ~InProcessNetwork();
  InProcessNetwork(const InProcessNetwork&) = delete;
  InProcessNetwork& operator=(const InProcessNetwork&) = delete;

  // A new participant with an id of its own.
  std::unique_ptr<Bus> Connect();

  struct Topics;  // one per message topic (in_process_bus.cc)

 private:
  std::unique_ptr<Topics> topics_;
  std::atomic<uint32_t> next_participant_{1};
};

}  // namespace remps

#endif  // REMPS_COMMON_TRANSPORT_IN_PROCESS_BUS_H_
