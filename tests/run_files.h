// Test helpers for the multi-process tests: reading a run directory, starting
// `remps run` in the background, and bounded waits (polling files and processes
// is the only way to follow another process; every wait has a deadline).

#ifndef REMPS_TESTS_RUN_FILES_H_
#define REMPS_TESTS_RUN_FILES_H_

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "common/base/number_list.h"

namespace remps {

// Runs `command` (bounded by `timeout` in the command itself) and returns its
// standard output and exit status; append " 2>&1" for standard error too.
inline std::pair<std::string, int> Capture(const std::string& command) {
  std::string output;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return {"", -1};
  std::array<char, 4096> buffer;
  while (size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe))
    output.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  return {output, WIFEXITED(status) ? WEXITSTATUS(status) : -1};
}

#ifdef REMPS_BIN_DIR
// The shell command that runs `remps ARGS` from this build, bounded to 120 s.
inline std::string RempsCommand(const std::string& args) {
  return "timeout 120 " + std::string(REMPS_BIN_DIR) + "/remps " + args;
}
#endif

// The whole of a file; empty if it does not exist (yet).
inline std::string Read(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// metrics.csv without its timing columns (names containing "_s"), which
// legitimately differ between runs; one line per row.
inline std::string MetricsWithoutTimes(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string out;
  std::vector<bool> keep;
  for (std::string line; std::getline(in, line);) {
    std::stringstream row(line);
    size_t c = 0;
    for (std::string cell; std::getline(row, cell, ','); ++c) {
      if (keep.size() <= c)
        keep.push_back(cell.find("_s") == std::string::npos);
      if (keep[c]) out += cell + ",";
    }
    out += "\n";
  }
  return out;
}

// The cells of the column named `name` of a CSV file with a header row, one
// per row (empty if there is no such column).
inline std::vector<std::string> Column(const std::filesystem::path& path,
                                       const std::string& name) {
  std::ifstream in(path);
  std::vector<std::string> cells;
  std::string line;
  if (!std::getline(in, line)) return cells;
  std::stringstream header(line);
  size_t index = 0;
  bool found = false;
  for (std::string cell; std::getline(header, cell, ','); ++index) {
    if (cell == name) {
      found = true;
      break;
    }
  }
  if (!found) return cells;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (size_t c = 0; c <= index && std::getline(row, cell, ','); ++c) {
    }
    cells.push_back(cell);
  }
  return cells;
}

// The number of lines of a file (header included, for metrics.csv).
inline size_t Rows(const std::filesystem::path& file) {
  const std::string text = Read(file);
  return std::count(text.begin(), text.end(), '\n');
}

// role (with actor index, e.g. "actor 1") -> pid, from a run's processes.txt.
inline std::map<std::string, pid_t> Processes(
    const std::filesystem::path& run) {
  std::map<std::string, pid_t> pids;
  std::stringstream in(Read(run / "processes.txt"));
  for (std::string line; std::getline(in, line);) {
    const size_t last = line.rfind(' ');
    const auto pid = last == std::string::npos
                         ? std::nullopt
                         : ParseUnsigned(line.substr(last + 1));
    if (pid) pids[line.substr(0, last)] = static_cast<pid_t>(*pid);
  }
  return pids;
}

// Writes a small REMPS experiment on the chain (10 000 transitions per
// iteration, the thesis's start θ = 0.2, ω = 0.8), with `extra` config text
// appended; returns `path`.
inline std::filesystem::path WriteChainConfig(const std::filesystem::path& path,
                                              const std::string& name,
                                              int iterations, int seed,
                                              const std::string& extra = "") {
  std::ofstream(path) << "name: \"" << name << "\"\n"
                      << R"pb(
        environment {
          chain {}
          initial_omega: 0.8
        }
        policy { chain { initial_theta: 0.2 } }
        algorithm { remps { epsilon: 0.01 projection: PROJECTION_STATIONARY } }
        transitions_per_iteration: 10000
      )pb"
                      << "iterations: " << iterations << "\nseed: " << seed
                      << "\n"
                      << extra;
  return path;
}

// Polls `done` every 20 ms until it holds (true) or `timeout` passes (false).
template <typename Predicate>
bool WaitFor(Predicate done, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

// Starts `remps run CONFIG --out RUN --actors N --domain D` in the background.
inline pid_t LaunchRun(const std::string& remps,
                       const std::filesystem::path& config,
                       const std::filesystem::path& run, int actors,
                       const std::string& domain) {
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string n = std::to_string(actors);
    execl(remps.c_str(), remps.c_str(), "run", config.c_str(), "--out",
          run.c_str(), "--actors", n.c_str(), "--domain", domain.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// Starts `argv` (argv[0] a path, or a name looked up on PATH) with its
// standard output and error in `log`; returns its pid.
inline pid_t StartLogged(const std::vector<std::string>& argv,
                         const std::filesystem::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    std::vector<char*> args;
    for (const std::string& a : argv)
      args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execvp(args[0], args.data());
    _exit(127);
  }
  return pid;
}

// Waits up to `timeout` for `pid` to end and returns its wait status; after the
// timeout it is stopped with SIGTERM first.
inline int WaitForExit(pid_t pid, std::chrono::seconds timeout) {
  int status = -1;
  if (!WaitFor([&] { return waitpid(pid, &status, WNOHANG) == pid; },
               timeout)) {
    kill(pid, SIGTERM);
    waitpid(pid, &status, 0);
  }
  return status;
}

}  // namespace remps

#endif  // REMPS_TESTS_RUN_FILES_H_
