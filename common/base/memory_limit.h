// How much memory this process may use: the machine's physical memory, or
// less where the process's control group says so (Slurm's --mem, a
// container's limit, systemd's MemoryMax). Budget checks read it so that a run
// which would be killed for memory is refused up front instead.
//
// cgroup v2: the smallest memory.max of the process's group and its ancestors
// (each applies); cgroup v1: memory.limit_in_bytes of its memory group and
// ancestors. "max", a number beyond the machine's memory, or a file that
// cannot be read: no limit from there.

#ifndef REMPS_COMMON_BASE_MEMORY_LIMIT_H_
#define REMPS_COMMON_BASE_MEMORY_LIMIT_H_

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace remps {

struct MemoryBound {
  uint64_t bytes = 0;
  // Where the figure comes from, for messages: "this machine's memory" or
  // "the cgroup limit in /sys/fs/cgroup/…/memory.max".
  std::string source;
};

// The cgroup limit below `physical_bytes`, if any: `proc_cgroup` is a file in
// the format of /proc/self/cgroup, `cgroup_root` where the hierarchies are
// mounted (/sys/fs/cgroup).
std::optional<MemoryBound> CgroupMemoryLimit(
    const std::filesystem::path& proc_cgroup,
    const std::filesystem::path& cgroup_root, uint64_t physical_bytes);

// This process's bound: the cgroup's limit where it is below the machine's
// memory, else the machine's memory.
MemoryBound MemoryAvailable();

}  // namespace remps

#endif  // REMPS_COMMON_BASE_MEMORY_LIMIT_H_
