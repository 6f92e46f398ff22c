#include "common/transport/dds/shared_memory_files.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <fstream>
#include <set>
#include <string_view>
#include <system_error>

namespace remps {
namespace {

// RTPS port numbering (the DDS-RTPS specification, 9.6.1.1): PB 7400 and DG
// 250, so a domain owns the 250 ports from 7400 + 250·domain.
constexpr uint32_t kPortBase = 7400, kDomainGain = 250;
// A participant's unicast discovery port is 7400 + 250·domain + 10 + 2·id
// (d1 = 10, PG = 2), its data port one above; ids up to 119 keep both inside
// the domain's ports.
constexpr uint32_t kUnicastOffset = 10, kParticipantGain = 2,
                   kMaxParticipantId = 119;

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

bool IsLockFile(const std::string& name) {
  return name.ends_with("_el") || name.ends_with("_sl");
}

// Whether some process holds the flock of the lock file at `path` (a file
// that cannot be opened counts as held: it is left alone).
bool LockIsHeld(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return true;
  const bool held = ::flock(fd, LOCK_EX | LOCK_NB) != 0;
  if (!held) ::flock(fd, LOCK_UN);
  ::close(fd);
  return held;
}

// Whether `port` (a participant's discovery port) or the data port above it
// has a lock file in `shm_dir`.
bool PortsHaveLockFiles(const std::filesystem::path& shm_dir, uint32_t port) {
  std::error_code error;
  return std::filesystem::exists(
             shm_dir / ("fastrtps_port" + std::to_string(port) + "_el"),
             error) ||
         std::filesystem::exists(
             shm_dir / ("fastrtps_port" + std::to_string(port + 1) + "_el"),
             error);
}

std::string ClaimPrefix(uint32_t domain_id) {
  return "remps_participant_" + std::to_string(domain_id) + "_";
}

}  // namespace

bool IsDomainClaimFile(const std::string& name, uint32_t domain_id) {
  return PortNumberIn(name, ClaimPrefix(domain_id), ".claim") >= 0;
}

bool IsDomainPortFile(const std::string& name, uint32_t domain_id) {
  long port = PortNumberIn(name, "fastrtps_port", "");
  if (port < 0) port = PortNumberIn(name, "sem.fastrtps_port", "_mutex");
  if (port < 0) port = PortNumberIn(name, "fastrtps_port", "_el");
  if (port < 0) port = PortNumberIn(name, "fastrtps_port", "_sl");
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
    if (IsDomainPortFile(name, domain_id) || IsDomainClaimFile(name, domain_id))
      candidates.push_back(name);
  }
  if (candidates.empty()) return removed;
  const std::set<std::string> mapped = MappedShmFiles(shm_dir);
  for (const std::string& name : candidates) {
    const bool held = IsLockFile(name) || IsDomainClaimFile(name, domain_id)
                          ? LockIsHeld(shm_dir / name)
                          : mapped.count(name) > 0;
    if (held) continue;
    if (std::filesystem::remove(shm_dir / name, error)) {
      removed.push_back(name);
    }
  }
  return removed;
}

bool IsDataSharingFileOf(const std::string& name, int64_t pid) {
  constexpr std::string_view kPrefix = "fast_datasharing_";
  if (!name.starts_with(kPrefix)) return false;
  // The GUID prefix: twelve bytes in hex, separated by dots.
  unsigned bytes[12];
  int consumed = 0;
  if (std::sscanf(name.c_str() + kPrefix.size(),
                  "%2x.%2x.%2x.%2x.%2x.%2x.%2x.%2x.%2x.%2x.%2x.%2x_%n",
                  &bytes[0], &bytes[1], &bytes[2], &bytes[3], &bytes[4],
                  &bytes[5], &bytes[6], &bytes[7], &bytes[8], &bytes[9],
                  &bytes[10], &bytes[11], &consumed) != 12 ||
      consumed == 0)
    return false;
  return bytes[4] == static_cast<unsigned>(pid & 0xff) &&
         bytes[5] == static_cast<unsigned>((pid >> 8) & 0xff);
}

std::vector<std::string> RemoveDataSharingFilesOf(
    const std::vector<int64_t>& pids, const std::filesystem::path& shm_dir) {
  std::vector<std::string> removed, candidates;
  std::error_code error;
  for (const auto& entry :
       std::filesystem::directory_iterator(shm_dir, error)) {
    const std::string name = entry.path().filename().string();
    for (const int64_t pid : pids) {
      if (IsDataSharingFileOf(name, pid)) {
        candidates.push_back(name);
        break;
      }
    }
  }
  if (candidates.empty()) return removed;
  const std::set<std::string> mapped = MappedShmFiles(shm_dir);
  for (const std::string& name : candidates) {
    if (mapped.count(name)) continue;  // a live participant's, pid aliased
    if (std::filesystem::remove(shm_dir / name, error)) removed.push_back(name);
  }
  return removed;
}

std::optional<uint32_t> ParticipantIdClearOfOldPorts(
    uint32_t domain_id, const std::filesystem::path& shm_dir) {
  const uint32_t first = kPortBase + kDomainGain * domain_id + kUnicastOffset;
  for (uint32_t id = 0; id <= kMaxParticipantId; ++id) {
    if (!PortsHaveLockFiles(shm_dir, first + kParticipantGain * id)) return id;
  }
  return std::nullopt;
}

std::unique_ptr<ParticipantIdClaim> ParticipantIdClaim::ClaimClearId(
    uint32_t domain_id, const std::filesystem::path& shm_dir) {
  const uint32_t first = kPortBase + kDomainGain * domain_id + kUnicastOffset;
  for (uint32_t id = 0; id <= kMaxParticipantId; ++id) {
    const uint32_t port = first + kParticipantGain * id;
    if (PortsHaveLockFiles(shm_dir, port)) continue;
    std::filesystem::path path =
        shm_dir / (ClaimPrefix(domain_id) + std::to_string(id) + ".claim");
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd);  // claimed by a participant being created
      continue;
    }
    // A participant that claims nothing (another program) may have taken the
    // ports between the check and the lock.
    if (PortsHaveLockFiles(shm_dir, port)) {
      ::close(fd);
      continue;
    }
    return std::unique_ptr<ParticipantIdClaim>(
        new ParticipantIdClaim(id, fd, std::move(path)));
  }
  return nullptr;
}

ParticipantIdClaim::~ParticipantIdClaim() {
  // Unlinked while still locked: a chooser that opened the file meanwhile
  // fails to lock it and moves on; the next one makes a new file.
  std::error_code error;
  std::filesystem::remove(path_, error);
  ::close(fd_);
}

}  // namespace remps
