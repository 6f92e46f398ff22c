#include "deploy/cli/security_command.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "common/base/data_dir.h"
#include "common/cli/command_line.h"

namespace remps {

int SecurityCommand(const std::vector<std::string>& args) {
  CLI::App app(
      "DDS Security material for secured runs: CAs, one certificate "
      "and key per participant, the signed governance and per-role "
      "permissions.",
      "remps security");
  ConfigureApp(app);
  app.require_subcommand(1);
  std::string dir, protection = "encrypt";
  unsigned actors = 0, actor = 0;
  CLI::App* init = app.add_subcommand(
      "init",
      "make the material for a run's learner, configurator, monitor "
      "and actors 0..N-1 in DIR");
  init->add_option("DIR", dir, "a new (or empty) directory")->required();
  init->add_option("--actors", actors, "actor identities to make")
      ->required()
      ->check(CLI::Range(0u, 256u));
  init->add_option(
          "--protection", protection,
          "encrypt (default: messages, submessages and payloads), data "
          "(payloads only: faster, headers unauthenticated) or sign "
          "(authenticated, sent in the clear); docs/security.md")
      ->check(CLI::IsMember({"encrypt", "data", "sign"}));
  CLI::App* add = app.add_subcommand(
      "add-actor", "add the identity of actor K to the material in DIR");
  add->add_option("DIR", dir, "the directory remps security init made")
      ->required();
  add->add_option("K", actor, "the actor id")->required();
  if (const auto exit = Parse(app, args)) return *exit;
  const std::filesystem::path script =
      DataDir() / "security" / "remps-security.sh";
  if (!std::filesystem::exists(script)) {
    std::fprintf(stderr,
                 "remps security: '%s' is missing (a broken install?)\n",
                 script.c_str());
    return 1;
  }
  std::vector<std::string> argv = {"bash", script.string()};
  if (init->parsed()) {
    argv.insert(argv.end(), {"init", dir, "--actors", std::to_string(actors),
                             "--protection", protection});
  } else {
    argv.insert(argv.end(), {"add-actor", dir, std::to_string(actor)});
  }
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> raw;
    for (std::string& a : argv) raw.push_back(a.data());
    raw.push_back(nullptr);
    execvp("bash", raw.data());
    _exit(127);
  }
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) != pid) {
    std::fprintf(stderr, "remps security: cannot run '%s'\n", script.c_str());
    return 1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace remps
