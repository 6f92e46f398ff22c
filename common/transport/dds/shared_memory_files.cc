#include "common/transport/dds/shared_memory_files.h"

#include <charconv>
#include <fstream>
#include <set>
#include <string_view>
#include <system_error>

namespace remps {
namespace {

// RTPS port numbering (the DDS-RTPS specification, 9.6.1.1): PB 7400 and DG
// 250, so a domain owns the 250 ports from 7400 + 250·domain.
constexpr uint32_t kPortBase = 7400, kDomainGain = 250;

// The number after `prefix` in `name` when `name` is prefix + digits +
// suffix; -1 otherwise.
long PortNumberIn(std::string_view name, std::string_view prefix,
                  std::string_view suffix) {
  if (!name.starts_with(prefix) || !name.ends_with(suffix)) return -1;
  const std::string_view digits =
      name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  long port = -1;
  const auto [end, error] =
      std::from_chars(digits.data(), digits.data() + digits.size(), port);
  if (digits.empty() || error != std::errc() ||
      end != digits.data() + digits.size()) {
    return -1;
  }
  return port;
}

// Every /dev/shm file some process on this machine has mapped.
std::set<std::string> MappedShmFiles(const std::filesystem::path& shm_dir) {
  const std::string marker = shm_dir.string() + "/";
  std::set<std::string> mapped;
  std::error_code error;
  for (const auto& proc : std::filesystem::directory_iterator("/proc", error)) {
    std::ifstream maps(proc.path() / "maps");
    for (std::string line; std::getline(maps, line);) {
      const size_t at = line.find(marker);
      if (at != std::string::npos) {
        mapped.insert(line.substr(at + marker.size()));
      }
    }
  }
  return mapped;
}

}  // namespace

bool IsDomainPortFile(const std::string& name, uint32_t domain_id) {
  long port = PortNumberIn(name, "fastrtps_port", "");
  if (port < 0) port = PortNumberIn(name, "sem.fastrtps_port", "_mutex");
  const long first = kPortBase + kDomainGain * static_cast<long>(domain_id);
  return port >= first && port < first + kDomainGain;
}

std::vector<std::string> RemoveUnusedDomainPorts(
    uint32_t domain_id, const std::filesystem::path& shm_dir) {
  std::vector<std::string> removed;
  std::error_code error;
  std::vector<std::string> candidates;
  for (const auto& entry :
       std::filesystem::directory_iterator(shm_dir, error)) {
    const std::string name = entry.path().filename().string();
    if (IsDomainPortFile(name, domain_id)) candidates.push_back(name);
  }
  if (candidates.empty()) return removed;
  const std::set<std::string> mapped = MappedShmFiles(shm_dir);
  for (const std::string& name : candidates) {
    if (mapped.count(name)) continue;
    if (std::filesystem::remove(shm_dir / name, error)) {
      removed.push_back(name);
    }
  }
  return removed;
}

}  // namespace remps
