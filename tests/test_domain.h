// DDS domain ids for the tests that start participants or processes. Tests
// run in parallel (ctest -j), and two runs on one domain share discovery
// traffic and shared-memory ports, so every such test takes a domain that no
// other test process on this machine holds: ReserveTestDomain() locks a file
// per domain (flock, exclusive, non-blocking) and keeps it locked until the
// process ends — however it ends, the kernel releases the lock, so nothing is
// left to clean up. The descriptors are close-on-exec: the processes a test
// starts do not inherit the reservation.

#ifndef REMPS_TESTS_TEST_DOMAIN_H_
#define REMPS_TESTS_TEST_DOMAIN_H_

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <mutex>
#include <string>

namespace remps {

// The domains tests may take. Domain ids above 232 do not fit the RTPS port
// scheme.
inline constexpr int kFirstTestDomain = 10, kLastTestDomain = 232;

// A domain id reserved for this process (a new one each call), or -1 if all
// are taken.
inline int ReserveTestDomain() {
  static std::mutex mutex;
  const std::lock_guard lock(mutex);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "remps-test-domains";
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  std::filesystem::permissions(dir, std::filesystem::perms::all, error);
  const int count = kLastTestDomain - kFirstTestDomain + 1;
  // Start where this process's id points, so that concurrent tests rarely
  // contend for the same file.
  const int start = static_cast<int>(::getpid() % count);
  for (int i = 0; i < count; ++i) {
    const int domain = kFirstTestDomain + (start + i) % count;
    const std::string path =
        (dir / (std::to_string(domain) + ".lock")).string();
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return domain;  // fd stays open
    ::close(fd);
  }
  return -1;
}

// The same, as command-line text.
inline std::string ReserveTestDomainText() {
  return std::to_string(ReserveTestDomain());
}

}  // namespace remps

#endif  // REMPS_TESTS_TEST_DOMAIN_H_
