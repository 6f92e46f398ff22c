#include "common/base/run_dir_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <string>

namespace remps {
namespace {

constexpr char kLockFile[] = "run.lock";
constexpr char kInheritedFdVariable[] = "REMPS_RUN_DIR_LOCK_FD";

// The descriptor a parent handed down for `path`, if it is one: open, on
// the same file, and holding its lock.
int InheritedLock(const std::filesystem::path& path) {
  const char* text = std::getenv(kInheritedFdVariable);
  if (text == nullptr) return -1;
  int fd = -1;
  const char* end = text + std::strlen(text);
  const auto [stop, error] = std::from_chars(text, end, fd);
  if (error != std::errc() || stop != end || fd < 0) return -1;
  struct stat held {
  }, wanted{};
  if (fstat(fd, &held) != 0 || stat(path.c_str(), &wanted) != 0 ||
      held.st_dev != wanted.st_dev || held.st_ino != wanted.st_ino)
    return -1;
  // The same open file: locking it again is a no-op that proves it is held.
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) return -1;
  unsetenv(kInheritedFdVariable);  // not for this process's own children
  fcntl(fd, F_SETFD, FD_CLOEXEC);
  return fd;
}

// The pid written in the lock file by its holder, or "another process".
std::string HolderOf(int fd) {
  char buffer[32] = {};
  const ssize_t n = pread(fd, buffer, sizeof buffer - 1, 0);
  long pid = 0;
  if (n > 0) {
    const auto [stop, error] = std::from_chars(buffer, buffer + n, pid);
    if (error == std::errc() && pid > 0)
      return "process " + std::to_string(pid);
  }
  return "another process";
}

void WritePid(int fd) {
  const std::string pid = std::to_string(getpid()) + "\n";
  if (ftruncate(fd, 0) == 0)
    (void)!pwrite(fd, pid.data(), pid.size(), 0);  // advisory, for messages
}

}  // namespace

Result<RunDirLock> RunDirLock::Acquire(const std::filesystem::path& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) {
    return IoError("run directory '" + dir.string() +
                   "' cannot be created: " + error.message());
  }
  const std::filesystem::path path = dir / kLockFile;
  if (const int inherited = InheritedLock(path); inherited >= 0) {
    WritePid(inherited);  // the learner holds it now
    return RunDirLock(inherited, path);
  }
  const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    return IoError("cannot open the lock of run directory '" + dir.string() +
                   "' (" + path.string() + "): " + std::strerror(errno));
  }
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int reason = errno;
    const std::string holder = HolderOf(fd);
    close(fd);
    if (reason != EWOULDBLOCK) {
      return IoError("cannot lock run directory '" + dir.string() +
                     "': " + std::strerror(reason));
    }
    return FailedPreconditionError(
        "run directory '" + dir.string() + "' is in use by " + holder +
        " (a run or a resume of it is going on); wait for it to end or choose "
        "another directory");
  }
  WritePid(fd);
  return RunDirLock(fd, path);
}

RunDirLock::Holding RunDirLock::Probe(const std::filesystem::path& dir) {
  const int fd = open((dir / kLockFile).c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Holding::kNoLockFile;
  // A shared lock conflicts with the holder's exclusive one and with nothing
  // else; it goes with the descriptor.
  const bool free = flock(fd, LOCK_SH | LOCK_NB) == 0;
  close(fd);
  return free ? Holding::kFree : Holding::kHeld;
}

RunDirLock::RunDirLock(RunDirLock&& other) noexcept
    : fd_(other.fd_), path_(std::move(other.path_)) {
  other.fd_ = -1;
}

RunDirLock& RunDirLock::operator=(RunDirLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) close(fd_);
    fd_ = other.fd_;
    path_ = std::move(other.path_);
    other.fd_ = -1;
  }
  return *this;
}

RunDirLock::~RunDirLock() {
  if (fd_ >= 0) close(fd_);  // the lock goes with the last descriptor
}

void RunDirLock::HandToChild() const {
  if (fd_ < 0) return;
  fcntl(fd_, F_SETFD, 0);
  char text[16];
  const auto [end, error] = std::to_chars(text, text + sizeof text - 1, fd_);
  *end = '\0';
  setenv(kInheritedFdVariable, text, 1);
}

}  // namespace remps
