#include "deploy/cli/config_command.h"

#include <google/protobuf/text_format.h>

#include <cstdio>

#include "common/base/file_io.h"
#include "common/cli/command_line.h"
#include "deploy/cli/run_command.h"

namespace remps {

int ConfigCommand(const std::vector<std::string>& args) {
  CLI::App app(
      "The config as a run would use it: overrides applied, checked, paths "
      "made absolute.",
      "remps config");
  ConfigureApp(app);
  std::string config_path, out;
  std::vector<std::string> overrides;
  app.add_option("CONFIG", config_path, "the experiment config file")
      ->required();
  app.add_option("--set", overrides,
                 "override one field: --set field.path=value (repeatable)")
      ->allow_extra_args(false);
  app.add_option("--out", out, "write it to this file instead of stdout");
  if (const auto exit = Parse(app, args)) return *exit;
  const auto config = LoadConfigWithOverrides(config_path, overrides, nullptr);
  if (!config) {
    std::fprintf(stderr, "remps config: %s\n",
                 config.error().message().c_str());
    return kExitUsage;
  }
  std::string text;
  google::protobuf::TextFormat::PrintToString(*config, &text);
  if (out.empty()) {
    std::fputs(text.c_str(), stdout);
    return kExitOk;
  }
  const Status written = WriteFileAtomically(out, text);
  if (!written) {
    std::fprintf(stderr, "remps config: %s\n",
                 written.error().message().c_str());
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace remps
