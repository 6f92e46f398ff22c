#include "common/base/memory_limit.h"

#include <unistd.h>

#include <charconv>
#include <fstream>
#include <sstream>
#include <string_view>
#include <vector>

namespace remps {
namespace {

// The number in a limit file, if it holds one below `physical`.
std::optional<uint64_t> LimitIn(const std::filesystem::path& file,
                                uint64_t physical) {
  std::ifstream in(file);
  std::string text;
  if (!(in >> text) || text == "max") return std::nullopt;
  uint64_t value = 0;
  const auto [end, error] =
      std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size())
    return std::nullopt;
  if (value == 0 || value >= physical) return std::nullopt;
  return value;
}

// The groups of `relative` and each ancestor up to (and with) the root,
// under `mount`.
std::vector<std::filesystem::path> GroupAndAncestors(
    const std::filesystem::path& mount, std::string_view relative) {
  std::vector<std::filesystem::path> groups;
  std::filesystem::path group = std::filesystem::path(relative).relative_path();
  while (true) {
    groups.push_back(mount / group);
    if (group.empty()) break;
    group = group.parent_path();
  }
  return groups;
}

}  // namespace

std::optional<MemoryBound> CgroupMemoryLimit(
    const std::filesystem::path& proc_cgroup,
    const std::filesystem::path& cgroup_root, uint64_t physical_bytes) {
  std::ifstream in(proc_cgroup);
  std::optional<MemoryBound> lowest;
  const auto consider = [&](const std::filesystem::path& file) {
    const auto limit = LimitIn(file, physical_bytes);
    if (limit && (!lowest || *limit < lowest->bytes))
      lowest = MemoryBound{*limit, "the cgroup limit in " + file.string()};
  };
  // Lines "ID:CONTROLLERS:PATH"; v2's is "0::PATH".
  for (std::string line; std::getline(in, line);) {
    const size_t first = line.find(':');
    const size_t second =
        first == std::string::npos ? first : line.find(':', first + 1);
    if (second == std::string::npos) continue;
    const std::string controllers = line.substr(first + 1, second - first - 1);
    const std::string_view path = std::string_view(line).substr(second + 1);
    if (controllers.empty()) {
      // v2 is mounted at the root, or at unified/ beside v1's hierarchies.
      for (const auto& mount : {cgroup_root, cgroup_root / "unified"}) {
        for (const auto& group : GroupAndAncestors(mount, path))
          consider(group / "memory.max");
      }
      continue;
    }
    std::istringstream names(controllers);
    for (std::string name; std::getline(names, name, ',');) {
      if (name != "memory") continue;
      for (const auto& group : GroupAndAncestors(cgroup_root / "memory", path))
        consider(group / "memory.limit_in_bytes");
    }
  }
  return lowest;
}

MemoryBound MemoryAvailable() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  const uint64_t physical =
      pages > 0 && page > 0
          ? static_cast<uint64_t>(pages) * static_cast<uint64_t>(page)
          : uint64_t{8} << 30;
  if (auto limit =
          CgroupMemoryLimit("/proc/self/cgroup", "/sys/fs/cgroup", physical)) {
    return *limit;
  }
  return {physical, "this machine's memory"};
}

}  // namespace remps
