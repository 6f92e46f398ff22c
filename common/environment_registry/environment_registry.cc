#include "common/environment_registry/environment_registry.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <set>
#include <sstream>

namespace remps {
namespace {

struct Registry {
  std::mutex mutex;
  std::map<std::string, EnvironmentRegistration> by_name;
  std::set<std::string> duplicated;
};

// Built on first use, so registrations from any translation unit's static
// initialisers find it constructed.
Registry& TheRegistry() {
  static Registry* registry = new Registry;
  return *registry;
}

std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (size_t k = 0; k < names.size(); ++k) {
    if (k > 0) out += k + 1 == names.size() ? " or " : ", ";
    out += "'" + names[k] + "'";
  }
  return out;
}

std::string NumberText(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

Status CheckParameters(const EnvironmentRegistration& registration,
                       const config::RegisteredEnvironmentConfig& given,
                       EnvironmentArguments& arguments) {
  const std::string path = "environment.registered.params";
  std::vector<std::string> declared;
  for (const ParameterSpec& p : registration.parameters)
    declared.push_back(p.name);
  for (const auto& [name, value] : given.params()) {
    const auto spec = std::find_if(
        registration.parameters.begin(), registration.parameters.end(),
        [&](const ParameterSpec& p) { return p.name == name; });
    if (spec == registration.parameters.end() && registration.open_parameters) {
      if (!std::isfinite(value)) {
        return OutOfRangeError(path + "[" + name + "] must be finite, got " +
                               NumberText(value));
      }
      arguments.params[name] = value;
      continue;
    }
    if (spec == registration.parameters.end()) {
      return InvalidArgumentError(
          path + ": '" + registration.name + "' has no parameter '" + name +
          "'" +
          (declared.empty() ? std::string(" (it takes none)")
                            : "; its parameters are " + Join(declared)));
    }
    if (!std::isfinite(value) || value < spec->low || value > spec->high) {
      return OutOfRangeError(
          path + "[" + name + "] must be in [" + NumberText(spec->low) + ", " +
          NumberText(spec->high) + "], got " + NumberText(value));
    }
    if (spec->integer && value != std::floor(value)) {
      return InvalidArgumentError(path + "[" + name +
                                  "] must be a whole number, got " +
                                  NumberText(value));
    }
  }
  for (const ParameterSpec& p : registration.parameters) {
    const auto it = given.params().find(p.name);
    arguments.params[p.name] =
        it == given.params().end() ? p.default_value : it->second;
  }
  return OkStatus();
}

Status CheckOptions(const EnvironmentRegistration& registration,
                    const config::RegisteredEnvironmentConfig& given,
                    EnvironmentArguments& arguments) {
  const std::string path = "environment.registered.options";
  std::vector<std::string> declared;
  for (const OptionSpec& o : registration.options) declared.push_back(o.name);
  for (const auto& [name, value] : given.options()) {
    if (std::find(declared.begin(), declared.end(), name) == declared.end()) {
      return InvalidArgumentError(
          path + ": '" + registration.name + "' has no option '" + name + "'" +
          (declared.empty() ? std::string(" (it takes none)")
                            : "; its options are " + Join(declared)));
    }
  }
  for (const OptionSpec& o : registration.options) {
    const auto it = given.options().find(o.name);
    if (it == given.options().end() || it->second.empty()) {
      if (o.required) {
        return InvalidArgumentError(path + "[" + o.name + "] is required by '" +
                                    registration.name + "': " + o.meaning);
      }
      arguments.options[o.name] = o.default_value;
    } else {
      arguments.options[o.name] = it->second;
    }
  }
  return OkStatus();
}

bool RegisteredTwice(const std::string& name) {
  Registry& registry = TheRegistry();
  std::lock_guard<std::mutex> lock(registry.mutex);
  return registry.duplicated.count(name) > 0;
}

}  // namespace

Status RequireFiniteNonNegative(double value, const std::string& path) {
  if (!(std::isfinite(value) && value >= 0)) {
    return OutOfRangeError(path + " must be finite and >= 0, got " +
                           std::to_string(value));
  }
  return OkStatus();
}

bool RegisterEnvironment(EnvironmentRegistration registration) {
  Registry& registry = TheRegistry();
  std::lock_guard<std::mutex> lock(registry.mutex);
  const std::string name = registration.name;
  if (!registry.by_name.emplace(name, std::move(registration)).second) {
    registry.duplicated.insert(name);
  }
  return true;
}

std::vector<std::string> RegisteredEnvironmentNames() {
  Registry& registry = TheRegistry();
  std::lock_guard<std::mutex> lock(registry.mutex);
  std::vector<std::string> names;
  for (const auto& [name, registration] : registry.by_name)
    names.push_back(name);
  return names;
}

const EnvironmentRegistration* FindRegisteredEnvironment(
    const std::string& name) {
  Registry& registry = TheRegistry();
  std::lock_guard<std::mutex> lock(registry.mutex);
  const auto it = registry.by_name.find(name);
  return it == registry.by_name.end() ? nullptr : &it->second;
}

std::string EnvironmentName(const config::EnvironmentConfig& env) {
  if (env.has_registered()) return env.registered().name();
  const auto* oneof = env.GetDescriptor()->FindOneofByName("kind");
  const auto* field = env.GetReflection()->GetOneofFieldDescriptor(env, oneof);
  return field == nullptr ? std::string() : field->name();
}

Result<ResolvedEnvironment> ResolveEnvironment(
    const config::EnvironmentConfig& env) {
  const std::string name = EnvironmentName(env);
  // For the messages only.
  const auto names = [] { return Join(RegisteredEnvironmentNames()); };
  if (env.kind_case() == config::EnvironmentConfig::KIND_NOT_SET) {
    return InvalidArgumentError(
        "environment: choose one of 'chain { ... }', 'cartpole { ... }', "
        "'racing { ... }', 'scr { ... }' or 'registered { name: \"...\" }' "
        "with a registered name (" +
        names() + ")");
  }
  if (env.has_registered() && name.empty()) {
    return InvalidArgumentError(
        "environment.registered.name is required: one of " + names());
  }
  if (RegisteredTwice(name)) {
    return FailedPreconditionError("environment '" + name +
                                   "' is registered twice in this program");
  }
  const EnvironmentRegistration* registration = FindRegisteredEnvironment(name);
  if (registration == nullptr) {
    return NotFoundError(
        "environment" +
        std::string(env.has_registered() ? ".registered.name" : "") +
        ": no environment '" + name +
        "' is registered in this program; registered: " + names());
  }
  ResolvedEnvironment resolved{registration, {env, {}, {}}};
  if (env.has_registered()) {
    REMPS_RETURN_IF_ERROR(
        CheckParameters(*registration, env.registered(), resolved.arguments));
    REMPS_RETURN_IF_ERROR(
        CheckOptions(*registration, env.registered(), resolved.arguments));
  }
  if (registration->validate) {
    REMPS_RETURN_IF_ERROR(registration->validate(resolved.arguments));
  }
  return resolved;
}

}  // namespace remps
