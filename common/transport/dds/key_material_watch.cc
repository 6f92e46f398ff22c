#include "common/transport/dds/key_material_watch.h"

#include <atomic>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/log/StdoutErrConsumer.hpp>
#include <memory>
#include <mutex>
#include <string_view>

namespace remps {
namespace {

namespace dds = eprosima::fastdds::dds;

std::atomic<uint64_t> undecodable{0};

class KeyMaterialConsumer final : public dds::LogConsumer {
 public:
  void Consume(const dds::Log::Entry& entry) override {
    if (entry.kind == dds::Log::Kind::Error) {
      errors_.Consume(entry);
    } else if (std::string_view(entry.message).find("No key material yet") !=
               std::string_view::npos) {
      undecodable.fetch_add(1, std::memory_order_relaxed);
    }
  }

 private:
  dds::StdoutErrConsumer errors_;
};

}  // namespace

void WatchKeyMaterial() {
  static std::once_flag once;
  std::call_once(once, [] {
    dds::Log::ClearConsumers();
    dds::Log::RegisterConsumer(std::make_unique<KeyMaterialConsumer>());
    dds::Log::SetVerbosity(dds::Log::Kind::Warning);
  });
}

uint64_t UndecodableMessages() {
  return undecodable.load(std::memory_order_relaxed);
}

}  // namespace remps
