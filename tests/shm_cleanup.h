// Test helpers for the shared-memory files of Fast DDS: a participant killed
// with SIGKILL (or stopped in the middle of its start-up) cannot remove its
// segments and port files, so tests that kill processes remove what they leave
// behind.

#ifndef REMPS_TESTS_SHM_CLEANUP_H_
#define REMPS_TESTS_SHM_CLEANUP_H_

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

namespace remps {

// Whether a process holds the flock of the file at `path`.
inline bool FileLockIsHeld(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool held = ::flock(fd, LOCK_EX | LOCK_NB) != 0;
  ::close(fd);
  return held;
}

// Removes the /dev/shm files of Fast DDS (segments, the port mutexes
// "sem.fastrtps_*", the data-sharing pools "fast_datasharing_*") that no
// running process maps, and remps's participant-id claims that nobody holds,
// that did not exist before: what a SIGKILLed participant leaves behind.
inline void RemoveOrphanedSegments(const std::set<std::string>& before) {
  std::set<std::string> mapped;
  for (const auto& proc : std::filesystem::directory_iterator("/proc")) {
    std::ifstream maps(proc.path() / "maps");
    for (std::string line; std::getline(maps, line);) {
      const size_t at = line.find("/dev/shm/");
      if (at != std::string::npos) mapped.insert(line.substr(at + 9));
    }
  }
  for (const auto& entry : std::filesystem::directory_iterator("/dev/shm")) {
    const std::string name = entry.path().filename().string();
    const bool fast_dds = name.rfind("fastrtps_", 0) == 0 ||
                          name.rfind("sem.fastrtps_", 0) == 0 ||
                          name.rfind("fast_datasharing_", 0) == 0;
    if (fast_dds && !before.count(name) && !mapped.count(name) &&
        !mapped.count(name.substr(0, name.size() - 3))) {
      std::filesystem::remove(entry.path());
    }
    const bool claim = name.rfind("remps_participant_", 0) == 0;
    if (claim && !before.count(name) && !FileLockIsHeld(entry.path()))
      std::filesystem::remove(entry.path());
  }
}

inline std::set<std::string> SegmentsNow() {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator("/dev/shm")) {
    names.insert(entry.path().filename().string());
  }
  return names;
}

}  // namespace remps

#endif  // REMPS_TESTS_SHM_CLEANUP_H_
