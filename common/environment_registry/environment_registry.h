// The one extension point for environments: a Conf-MDP (and, if it has one,
// its exact model) is known to every part of remps — config validation, the
// in-process sampler, remps-actor, `remps run`, collect/fit/evaluate, sweep —
// by the name it registers here, and by nothing else.
//
// An environment lives in a folder of its own under common/environments/
// whose CMakeLists.txt declares it with remps_environment(); one source file
// there registers it at start-up:
//
//   REMPS_REGISTER_ENVIRONMENT(QueueRegistration());
//
// A config names it `environment { registered { name: "queue" params { key:
// "service_cost" value: 0.5 } } }`; the registry checks the parameters against
// the declared ones (unknown names, ranges, integers) before `make` sees them.
// The built-in tasks register the same way under their typed config field's
// name ("chain", "cartpole", "racing", "scr") and read that message instead.

#ifndef REMPS_COMMON_ENVIRONMENT_REGISTRY_ENVIRONMENT_REGISTRY_H_
#define REMPS_COMMON_ENVIRONMENT_REGISTRY_ENVIRONMENT_REGISTRY_H_

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/base/status.h"
#include "common/cmdp/conf_mdp.h"
#include "common/cmdp/finite_cmdp.h"
#include "common/model/transition_model.h"
#include "experiment.pb.h"

namespace remps {

// A numeric parameter of a registered environment.
struct ParameterSpec {
  std::string name;
  double default_value = 0;
  double low = 0, high = 0;  // the admissible closed range
  bool integer = false;      // a count: only whole numbers are accepted
  std::string meaning;       // one line, for `remps environments`
};

// A text option (a path, a module name) of a registered environment.
struct OptionSpec {
  std::string name;
  std::string default_value;  // empty and `required`: must be given
  bool required = false;
  std::string meaning;
  // A file or directory: where the value names one (it contains a '/' or
  // ends in ".py"), a relative one is made absolute against the directory
  // `remps run` starts in, since the roles may run elsewhere.
  bool path = false;
};

// What `make` and the other hooks receive: the whole environment config, and
// for `registered` environments every declared parameter and option, checked,
// with defaults filled in.
struct EnvironmentArguments {
  const config::EnvironmentConfig& config;
  std::map<std::string, double> params;
  std::map<std::string, std::string> options;

  double param(const std::string& name) const { return params.at(name); }
  int int_param(const std::string& name) const {
    return static_cast<int>(params.at(name));
  }
  const std::string& option(const std::string& name) const {
    return options.at(name);
  }
};

struct EnvironmentRegistration {
  std::string name;     // as configs name it
  std::string summary;  // one line
  std::vector<ParameterSpec> parameters;
  std::vector<OptionSpec> options;
  // True: any finite numeric parameter is accepted and passed on, besides the
  // declared ones (an environment whose parameters are defined elsewhere: one
  // written in Python takes them as keyword arguments).
  bool open_parameters = false;
  // Further checks of the config, after the declared ones (the typed kinds
  // check their message here); errors name the config path. Optional.
  std::function<Status(const EnvironmentArguments&)> validate;
  // Builds an environment; the registry then configures it with
  // environment.initial_omega or the configuration space's default. Required.
  std::function<Result<std::unique_ptr<ConfMdp>>(const EnvironmentArguments&)>
      make;
  // The exact transition model P_ω (REMPS with model.exact). Optional: without
  // it REMPS needs a learned model (remps collect, remps fit).
  std::function<Result<std::unique_ptr<TransitionModel>>(
      const EnvironmentArguments&)>
      make_exact_model;
  // The exact tables as a function of ω, for the finite-CMDP algorithms.
  // Optional.
  std::function<Result<FiniteCmdpFamily>(const EnvironmentArguments&)>
      make_finite_family;
  // J(θ, ω) in closed form, reported beside the sampled return. Optional.
  std::function<std::optional<double>(const EnvironmentArguments&,
                                      std::span<const double> theta,
                                      std::span<const double> omega)>
      exact_average_reward;
};

// Adds `registration` to the process's registry; returns true so that it can
// initialise a static (REMPS_REGISTER_ENVIRONMENT). A second registration of a
// name is kept as an error that every lookup of that name reports.
bool RegisterEnvironment(EnvironmentRegistration registration);

// For validate(): OkStatus if `value` is finite and >= 0, else an error
// naming `path` (a config field) and the value.
Status RequireFiniteNonNegative(double value, const std::string& path);

// The registered names, sorted.
std::vector<std::string> RegisteredEnvironmentNames();

// The registration named `name`, or nullptr.
const EnvironmentRegistration* FindRegisteredEnvironment(
    const std::string& name);

// The name `env` selects: its typed field's name, or registered.name.
// Empty when no kind is set.
std::string EnvironmentName(const config::EnvironmentConfig& env);

// A checked view of `env`: its registration and its arguments. Fails naming
// the config path for no kind, an unknown name, an undeclared, out-of-range or
// fractional parameter, a missing required option, or the registration's own
// validate().
struct ResolvedEnvironment {
  const EnvironmentRegistration* registration;
  EnvironmentArguments arguments;
};
Result<ResolvedEnvironment> ResolveEnvironment(
    const config::EnvironmentConfig& env);

}  // namespace remps

#define REMPS_ENVIRONMENT_CONCAT_INNER(a, b) a##b
#define REMPS_ENVIRONMENT_CONCAT(a, b) REMPS_ENVIRONMENT_CONCAT_INNER(a, b)
// Registers an EnvironmentRegistration at start-up (file scope, in the
// environment's own folder).
#define REMPS_REGISTER_ENVIRONMENT(registration)               \
  [[maybe_unused]] static const bool REMPS_ENVIRONMENT_CONCAT( \
      remps_environment_registered_, __LINE__) =               \
      ::remps::RegisterEnvironment(registration)

#endif  // REMPS_COMMON_ENVIRONMENT_REGISTRY_ENVIRONMENT_REGISTRY_H_
