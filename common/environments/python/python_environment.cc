#include "common/environments/python/python_environment.h"

#include <mutex>

#include "common/environment_registry/environment_registry.h"

namespace remps {
namespace {

std::mutex& MakerMutex() {
  static std::mutex* mutex = new std::mutex;
  return *mutex;
}

PythonEnvironmentMaker& Maker() {
  static PythonEnvironmentMaker* maker = new PythonEnvironmentMaker;
  return *maker;
}

Status ValidatePython(const EnvironmentArguments& args) {
  const std::string& module = args.option("module");
  if (module.find_first_of("\n\r") != std::string::npos) {
    return InvalidArgumentError(
        "environment.registered.options[module] must be one line");
  }
  return OkStatus();
}

Result<std::unique_ptr<ConfMdp>> MakePython(const EnvironmentArguments& args) {
  PythonEnvironmentMaker maker;
  {
    std::lock_guard<std::mutex> lock(MakerMutex());
    maker = Maker();
  }
  if (!maker) {
    return FailedPreconditionError(
        "environment 'python' (" + args.option("module") +
        "): this program does not host Python environments (remps, "
        "remps-actor, remps-learner and remps-configurator do)");
  }
  return maker(PythonEnvironmentSource{.module = args.option("module"),
                                       .class_name = args.option("class"),
                                       .path = args.option("path"),
                                       .params = args.params});
}

REMPS_REGISTER_ENVIRONMENT((EnvironmentRegistration{
    .name = "python",
    .summary = "a Conf-MDP written in Python (a class in a module or a .py "
               "file); params are its keyword arguments",
    .options = {{.name = "module",
                 .required = true,
                 .meaning = "the module name, or a path to a .py file",
                 .path = true},
                {.name = "class",
                 .required = true,
                 .meaning = "the environment's class in that module"},
                {.name = "path",
                 .meaning = "a directory searched for the module first",
                 .path = true}},
    .open_parameters = true,
    .validate = ValidatePython,
    .make = MakePython}));

}  // namespace

bool SetPythonEnvironmentMaker(PythonEnvironmentMaker maker) {
  std::lock_guard<std::mutex> lock(MakerMutex());
  Maker() = std::move(maker);
  return true;
}

}  // namespace remps
