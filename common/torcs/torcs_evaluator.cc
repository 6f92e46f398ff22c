#include "common/torcs/torcs_evaluator.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace remps {
namespace {

namespace fs = std::filesystem;

std::string Tail(const fs::path& file, size_t lines) {
  std::ifstream in(file);
  std::vector<std::string> all;
  for (std::string line; std::getline(in, line);) all.push_back(line);
  std::string out;
  for (size_t k = all.size() > lines ? all.size() - lines : 0; k < all.size();
       ++k) {
    out += "\n  " + all[k];
  }
  return out;
}

// `dir` holds a link to every entry of `source` but `except`, which becomes a
// real directory (returned) to be filled by the caller.
Result<fs::path> LinkAllBut(const fs::path& source, const fs::path& dir,
                            const std::string& except) {
  std::error_code error;
  fs::create_directories(dir, error);
  for (const auto& entry : fs::directory_iterator(source, error)) {
    const std::string name = entry.path().filename().string();
    if (name == except) continue;
    fs::create_symlink(entry.path(), dir / name, error);
    if (error) {
      return IoError("cannot link " + entry.path().string() + " into " +
                     dir.string() + ": " + error.message());
    }
  }
  if (error) return IoError("cannot list " + source.string());
  fs::create_directories(dir / except, error);
  if (error) return IoError("cannot create " + (dir / except).string());
  return dir / except;
}

// A data directory of links in which drivers/ROBOT/INDEX/ is real and holds
// links to the installed files but default.xml, which the caller writes.
Result<fs::path> PrivateDataDir(const TorcsInstallation& torcs,
                                const TorcsRaceSpec& race,
                                const fs::path& data) {
  REMPS_ASSIGN_OR_RETURN(const fs::path drivers,
                         LinkAllBut(torcs.data_dir, data, "drivers"));
  REMPS_ASSIGN_OR_RETURN(
      const fs::path robot,
      LinkAllBut(torcs.data_dir / "drivers", drivers, race.robot));
  REMPS_ASSIGN_OR_RETURN(const fs::path index,
                         LinkAllBut(torcs.data_dir / "drivers" / race.robot,
                                    robot, std::to_string(race.robot_index)));
  std::error_code error;
  const fs::path installed = torcs.data_dir / "drivers" / race.robot /
                             std::to_string(race.robot_index);
  for (const auto& entry : fs::directory_iterator(installed, error)) {
    if (entry.path().filename() == "default.xml") continue;
    fs::create_symlink(entry.path(), index / entry.path().filename(), error);
  }
  if (error) return IoError("cannot link " + installed.string());
  return index / "default.xml";
}

struct Exit {
  bool timed_out = false;
  int status = 0;
};

// Runs argv in `cwd` with output to `log`, in a process group of its own;
// kills the group after `timeout`. Waits on a pidfd: no polling.
Result<Exit> RunBounded(const std::vector<std::string>& argv,
                        const fs::path& cwd, const fs::path& log,
                        const std::string& library_path,
                        std::chrono::milliseconds timeout) {
  const pid_t pid = fork();
  if (pid < 0) return IoError("cannot fork to start TORCS");
  if (pid == 0) {
    setpgid(0, 0);
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      close(fd);
    }
    const int null = open("/dev/null", O_RDONLY);
    if (null >= 0) dup2(null, STDIN_FILENO);
    if (chdir(cwd.c_str()) != 0) _exit(126);
    setenv("LD_LIBRARY_PATH", library_path.c_str(), 1);
    std::vector<char*> args;
    for (const std::string& a : argv)
      args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  setpgid(pid, pid);
  const int pidfd = static_cast<int>(syscall(SYS_pidfd_open, pid, 0));
  Exit exit;
  if (pidfd >= 0) {
    pollfd p{.fd = pidfd, .events = POLLIN, .revents = 0};
    int ready;
    do {
      ready = poll(&p, 1, static_cast<int>(timeout.count()));
    } while (ready < 0 && errno == EINTR);
    close(pidfd);
    if (ready == 0) {
      exit.timed_out = true;
      kill(-pid, SIGKILL);
    }
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  exit.status = status;
  return exit;
}

std::string Describe(int status) {
  if (WIFEXITED(status)) {
    return "exited with status " + std::to_string(WEXITSTATUS(status));
  }
  if (WIFSIGNALED(status)) {
    return std::string("died of ") + strsignal(WTERMSIG(status));
  }
  return "ended oddly";
}

// The one results file TORCS wrote for `race_name`.
Result<fs::path> ResultsFile(const fs::path& local, const std::string& name) {
  std::error_code error;
  const fs::path dir = local / "results" / name;
  for (const auto& entry : fs::directory_iterator(dir, error)) {
    if (entry.path().extension() == ".xml") return entry.path();
  }
  return NotFoundError("TORCS wrote no results in " + dir.string());
}

}  // namespace

Result<TorcsInstallation> TorcsInstallation::Find(TorcsInstallation where) {
  for (const fs::path& needed :
       {where.lib_dir / "torcs-bin", where.lib_dir / "setup_linux.sh",
        where.data_dir / "config" / "raceman" / "quickrace.xml"}) {
    if (!fs::exists(needed)) {
      return NotFoundError(
          "TORCS is not installed: no " + needed.string() +
          " (apt-get install torcs, or deploy/install_deps.sh)");
    }
  }
  return where;
}

fs::path TorcsInstallation::robot_setup(const TorcsRaceSpec& race) const {
  return data_dir / "drivers" / race.robot / std::to_string(race.robot_index) /
         "default.xml";
}

bool TorcsInstallation::HasTrack(const TorcsRaceSpec& race) const {
  return fs::exists(data_dir / "tracks" / race.category / race.track /
                    (race.track + ".xml"));
}

Result<TorcsEvaluation> EvaluateTorcsSetup(const TorcsInstallation& torcs,
                                           const TorcsRaceSpec& race,
                                           std::span<const double> omega,
                                           const TorcsOptions& options) {
  if (!torcs.HasTrack(race)) {
    return NotFoundError(
        "TORCS has no " + race.category + " track '" + race.track + "' (" +
        (torcs.data_dir / "tracks" / race.category).string() + ")");
  }
  if (!fs::exists(torcs.robot_setup(race))) {
    return NotFoundError("TORCS has no robot " + race.robot + " " +
                         std::to_string(race.robot_index) + " (" +
                         torcs.robot_setup(race).string() + ")");
  }
  const auto start = std::chrono::steady_clock::now();
  const fs::path root =
      options.work_root.empty() ? fs::temp_directory_path() : options.work_root;
  std::string pattern = (root / "remps-torcs-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) {
    return IoError("cannot create a directory in " + root.string());
  }
  const fs::path dir = pattern;
  struct Cleanup {
    fs::path dir;
    bool keep;
    ~Cleanup() {
      std::error_code ignored;
      if (!keep) fs::remove_all(dir, ignored);
    }
  } cleanup{dir, options.keep_files};

  const fs::path data = dir / "data", local = dir / "local";
  REMPS_ASSIGN_OR_RETURN(const fs::path setup_file,
                         PrivateDataDir(torcs, race, data));
  TorcsEvaluation evaluation;
  REMPS_ASSIGN_OR_RETURN(
      evaluation.setup,
      WriteTorcsSetup(torcs.robot_setup(race), omega, setup_file));
  const std::string race_name = "remps";
  const fs::path race_file = dir / (race_name + ".xml");
  REMPS_RETURN_IF_ERROR(
      WriteTorcsRace(torcs.data_dir / "config" / "raceman" / "quickrace.xml",
                     race, race_file));
  std::error_code error;
  fs::create_directories(local, error);
  const std::string libs = (torcs.lib_dir / "lib").string();
  const auto remaining = [&] {
    return std::max(
        std::chrono::milliseconds(1),
        options.timeout - std::chrono::duration_cast<std::chrono::milliseconds>(
                              std::chrono::steady_clock::now() - start));
  };
  // TORCS's own first-run step: its configuration into the local directory.
  REMPS_ASSIGN_OR_RETURN(
      const Exit set_up,
      RunBounded({"/bin/bash", (torcs.lib_dir / "setup_linux.sh").string(),
                  local.string()},
                 data, dir / "setup.log", libs, remaining()));
  const std::string what = "TORCS (" + race.track + ", " + race.robot + " " +
                           std::to_string(race.robot_index) + ")";
  const auto stopped = [&](const fs::path& output) {
    return MakeError(ErrorCode::kDeadlineExceeded,
                     what + " did not finish within " +
                         std::to_string(options.timeout.count()) +
                         " ms and was stopped" + Tail(output, 3));
  };
  if (set_up.timed_out) return stopped(dir / "setup.log");
  if (!WIFEXITED(set_up.status) || WEXITSTATUS(set_up.status) != 0) {
    return FailedPreconditionError("TORCS's setup_linux.sh " +
                                   Describe(set_up.status) +
                                   Tail(dir / "setup.log", 5));
  }
  const fs::path log = dir / "torcs.log";
  REMPS_ASSIGN_OR_RETURN(
      const Exit ran,
      RunBounded({(torcs.lib_dir / "torcs-bin").string(), "-l", local.string(),
                  "-L", torcs.lib_dir.string(), "-D", data.string(), "-r",
                  race_file.string()},
                 data, log, libs, remaining()));
  if (ran.timed_out) return stopped(log);
  if (!WIFEXITED(ran.status) || WEXITSTATUS(ran.status) != 0) {
    return FailedPreconditionError(what + " " + Describe(ran.status) +
                                   Tail(log, 5));
  }
  const auto results = ResultsFile(local, race_name);
  if (!results) {
    return FailedPreconditionError(what + ": " + results.error().message() +
                                   Tail(log, 5));
  }
  REMPS_ASSIGN_OR_RETURN(evaluation.result, ReadTorcsResult(*results));
  evaluation.completed = evaluation.result.laps >= race.laps;
  evaluation.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  return evaluation;
}

}  // namespace remps
