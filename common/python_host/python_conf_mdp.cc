#include "common/python_host/python_conf_mdp.h"

#include <pybind11/embed.h>
#include <pybind11/numpy.h>

#include <cmath>
#include <filesystem>

#include "common/python_bindings/rng_binding.h"
#include "common/python_host/python_interpreter.h"

namespace py = pybind11;

namespace remps {
namespace {

// What every clone shares: the class, its arguments and the spaces read from
// the first instance. Destroyed under the GIL.
struct PythonClass {
  py::object cls;
  py::dict kwargs;
  std::string label;  // "module:Class", in every message
  EnvSpec spec;
  bool discrete_action = false;
};

void DeleteUnderGil(PythonClass* c) {
  py::gil_scoped_acquire gil;
  delete c;
}

// `value` as a flat vector of doubles (numpy's conversion rules).
std::vector<double> Doubles(const py::handle& value) {
  const auto array =
      py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
          value);
  if (!array) throw py::type_error("not an array of numbers");
  return std::vector<double>(array.data(), array.data() + array.size());
}

Space ReadSpace(const py::object& space, const std::string& what) {
  if (py::hasattr(space, "n")) {
    const int n = space.attr("n").cast<int>();
    if (n < 2) throw py::value_error(what + ".n must be at least 2");
    return Space::Discrete(n);
  }
  if (!py::hasattr(space, "low") || !py::hasattr(space, "high")) {
    throw py::type_error(what +
                         " must be a Box (.low, .high) or a Discrete (.n)");
  }
  std::vector<double> low = Doubles(space.attr("low"));
  std::vector<double> high = Doubles(space.attr("high"));
  if (low.empty() || low.size() != high.size()) {
    throw py::value_error(what +
                          ": .low and .high must have one non-empty shape");
  }
  for (size_t k = 0; k < low.size(); ++k) {
    if (std::isnan(low[k]) || std::isnan(high[k]) || low[k] > high[k]) {
      throw py::value_error(what + ": bound " + std::to_string(k) +
                            " has low > high or a NaN");
    }
  }
  return Space::Box(std::move(low), std::move(high));
}

ConfigurationSpace ReadConfigurationSpace(const py::object& space) {
  ConfigurationSpace out;
  out.low = Doubles(space.attr("low"));
  out.high = Doubles(space.attr("high"));
  const char* default_name =
      py::hasattr(space, "default") ? "default" : "default_value";
  out.default_value = Doubles(space.attr(default_name));
  if (py::hasattr(space, "names") && !space.attr("names").is_none()) {
    for (const auto& name : space.attr("names")) {
      out.names.push_back(py::str(name));
    }
  } else {
    for (size_t k = 0; k < out.low.size(); ++k) {
      out.names.push_back("omega_" + std::to_string(k));
    }
  }
  if (py::hasattr(space, "units") && !space.attr("units").is_none()) {
    for (const auto& unit : space.attr("units")) {
      out.units.push_back(py::str(unit));
    }
    if (out.units.size() != out.names.size()) {
      throw py::value_error(
          "configuration_space: units must have one entry per coordinate");
    }
  }
  if (out.low.empty() || out.high.size() != out.low.size() ||
      out.default_value.size() != out.low.size() ||
      out.names.size() != out.low.size()) {
    throw py::value_error(
        "configuration_space: names, low, high and default must have one "
        "non-empty length");
  }
  const Status valid = out.Validate(out.default_value);
  if (!valid) {
    throw py::value_error(
        "configuration_space: its default is not inside it: " +
        valid.error().message());
  }
  return out;
}

py::object ImportModule(const PythonEnvironmentSource& source) {
  py::module_ sys = py::module_::import("sys");
  if (!source.path.empty()) sys.attr("path").attr("insert")(0, source.path);
  const std::filesystem::path file(source.module);
  if (file.extension() != ".py") {
    return py::module_::import(source.module.c_str());
  }
  // A file: loaded under a name of its own, once per process.
  const std::string name = "remps_environment_" + file.stem().string();
  py::dict modules = sys.attr("modules");
  if (modules.contains(name)) return modules[name.c_str()];
  py::module_ util = py::module_::import("importlib.util");
  py::object spec = util.attr("spec_from_file_location")(name, file.string());
  if (spec.is_none() || !std::filesystem::exists(file)) {
    throw py::value_error("no such file: " + file.string());
  }
  py::object module = util.attr("module_from_spec")(spec);
  modules[name.c_str()] = module;
  try {
    spec.attr("loader").attr("exec_module")(module);
  } catch (...) {
    modules.attr("pop")(name);
    throw;
  }
  return module;
}

class PythonConfMdp final : public ConfMdp {
 public:
  // Under the GIL.
  PythonConfMdp(std::shared_ptr<const PythonClass> cls, py::object instance)
      : class_(std::move(cls)),
        instance_(std::move(instance)),
        omega_(class_->spec.configuration_space.default_value) {
    auto view = std::make_unique<PyRng>();
    rng_view_ = view.get();
    // A view built here and handed to Python, which owns it from now on.
    rng_view_object_ = py::cast(std::move(view));
    instance_.attr("np_random") = rng_view_object_;
  }

  ~PythonConfMdp() override {
    py::gil_scoped_acquire gil;
    instance_ = py::object();
    rng_view_object_ = py::object();
  }

  const EnvSpec& spec() const override { return class_->spec; }

  Status Configure(std::span<const double> omega) override {
    REMPS_RETURN_IF_ERROR(class_->spec.configuration_space.Validate(omega));
    py::gil_scoped_acquire gil;
    try {
      instance_.attr("configure")(py::array_t<double>(
          static_cast<py::ssize_t>(omega.size()), omega.data()));
    } catch (const std::exception& e) {
      return FailedPreconditionError(Where("configure()") + ": " + e.what());
    }
    omega_.assign(omega.begin(), omega.end());
    return OkStatus();
  }

  std::span<const double> configuration() const override { return omega_; }

  void Reset(Rng& rng, std::span<double> observation) override {
    py::gil_scoped_acquire gil;
    steps_ = 0;
    running_ = true;
    status_ = OkStatus();
    if (!broken_.empty()) return Fail("reset()", broken_);
    Rng copy = rng;
    const uint64_t seed = copy();
    try {
      rng_view_->Point(&rng);
      py::object result = instance_.attr("reset")(py::arg("seed") = seed);
      rng_view_->Point(nullptr);
      if (py::isinstance<py::tuple>(result)) result = result[py::int_(0)];
      ReadObservation(result, "reset()", observation);
    } catch (const std::exception& e) {
      rng_view_->Point(nullptr);
      Fail("reset()", e.what());
    }
  }

  StepOutcome Step(std::span<const double> action, Rng& rng,
                   std::span<double> observation) override {
    py::gil_scoped_acquire gil;
    ++steps_;
    const std::string call = "step() at step " + std::to_string(steps_);
    if (!broken_.empty()) {
      Fail(call, broken_);
      return {.reward = 0, .kind = StepKind::kTerminal};
    }
    try {
      py::object python_action =
          class_->discrete_action
              ? py::object(py::int_(static_cast<long>(action[0])))
              : py::object(py::array_t<double>(
                    static_cast<py::ssize_t>(action.size()), action.data()));
      rng_view_->Point(&rng);
      py::object result = instance_.attr("step")(python_action);
      rng_view_->Point(nullptr);
      const py::tuple parts = result.cast<py::tuple>();
      if (parts.size() < 3 || parts.size() > 5) {
        throw py::value_error(
            "returned a tuple of " + std::to_string(parts.size()) +
            " items; expected (obs, reward, terminated, truncated, info)");
      }
      // Old Gym's (obs, reward, done, info) would read its info as
      // "truncated" and its done as "terminated", time limits included.
      if (parts.size() == 4 && py::isinstance<py::dict>(parts[3])) {
        throw py::value_error(
            "returned (obs, reward, done, info), the old Gym step API; return "
            "(obs, reward, terminated, truncated, info) as Gymnasium does "
            "(terminated: the episode reached a terminal state; truncated: it "
            "was cut short, by a time limit)");
      }
      ReadObservation(parts[0], call, observation);
      const double reward = parts[1].cast<double>();
      if (!std::isfinite(reward)) {
        throw py::value_error("returned the reward " + std::to_string(reward));
      }
      const bool terminated = parts[2].cast<bool>();
      const bool truncated = parts.size() >= 4 ? parts[3].cast<bool>() : false;
      const int limit = class_->spec.max_episode_steps;
      StepKind kind = StepKind::kRunning;
      if (terminated) {
        kind = StepKind::kTerminal;
      } else if (truncated || (limit > 0 && steps_ >= limit)) {
        kind = StepKind::kTimeLimit;
      }
      if (kind != StepKind::kRunning) running_ = false;
      return {.reward = reward, .kind = kind};
    } catch (const std::exception& e) {
      rng_view_->Point(nullptr);
      Fail(call, e.what());
      return {.reward = 0, .kind = StepKind::kTerminal};
    }
  }

  bool episode_running() const override { return running_; }

  std::unique_ptr<ConfMdp> Clone() const override {
    py::gil_scoped_acquire gil;
    try {
      py::object instance = class_->cls(**class_->kwargs);
      auto clone = std::make_unique<PythonConfMdp>(class_, std::move(instance));
      clone->instance_.attr("configure")(py::array_t<double>(
          static_cast<py::ssize_t>(omega_.size()), omega_.data()));
      clone->omega_ = omega_;
      return clone;
    } catch (const std::exception& e) {
      // Clone() cannot fail by its contract: the clone's first episode does.
      auto broken = std::make_unique<PythonConfMdp>(class_, instance_);
      broken->broken_ = Where("a copy for another thread") + ": " + e.what();
      return broken;
    }
  }

  Status status() const override { return status_; }

 private:
  std::string Where(const std::string& call) const {
    return "python environment " + class_->label + ", " + call;
  }

  void Fail(const std::string& call, const std::string& why) {
    running_ = false;
    status_ = FailedPreconditionError(Where(call) + ": " + why);
  }

  // Checks and copies an observation, throwing what is wrong with it.
  void ReadObservation(const py::handle& value, const std::string& call,
                       std::span<double> observation) {
    const std::vector<double> values = Doubles(value);
    const Space& space = class_->spec.observation_space;
    if (values.size() != observation.size()) {
      throw py::value_error(call + " returned an observation of " +
                            std::to_string(values.size()) +
                            " values; observation_space has " +
                            std::to_string(observation.size()));
    }
    for (size_t k = 0; k < values.size(); ++k) {
      if (!std::isfinite(values[k])) {
        throw py::value_error("observation[" + std::to_string(k) + "] is " +
                              std::to_string(values[k]));
      }
      if (values[k] < space.low()[k] || values[k] > space.high()[k]) {
        throw py::value_error("observation[" + std::to_string(k) +
                              "] = " + std::to_string(values[k]) +
                              " is outside observation_space");
      }
      observation[k] = values[k];
    }
  }

  std::shared_ptr<const PythonClass> class_;
  py::object instance_;
  py::object rng_view_object_;
  PyRng* rng_view_ = nullptr;  // owned by rng_view_object_
  std::vector<double> omega_;
  int steps_ = 0;
  bool running_ = false;
  Status status_ = OkStatus();
  std::string broken_;  // why this clone could not be made
};

}  // namespace

Result<std::unique_ptr<ConfMdp>> MakePythonConfMdp(
    const PythonEnvironmentSource& source) {
  REMPS_RETURN_IF_ERROR(EnsurePythonInterpreter());
  const std::string label = source.module + ":" + source.class_name;
  py::gil_scoped_acquire gil;
  try {
    py::object module = ImportModule(source);
    if (!py::hasattr(module, source.class_name.c_str())) {
      return NotFoundError("python environment " + label + ": module " +
                           source.module + " has no '" + source.class_name +
                           "'");
    }
    py::object cls_object = module.attr(source.class_name.c_str());
    py::dict kwargs;
    for (const auto& [name, value] : source.params) {
      kwargs[py::str(name)] = value;
    }
    py::object instance = cls_object(**kwargs);
    for (const char* attribute :
         {"observation_space", "action_space", "configuration_space", "reset",
          "step", "configure"}) {
      if (!py::hasattr(instance, attribute)) {
        return InvalidArgumentError("python environment " + label +
                                    " has no '" + attribute + "'");
      }
    }
    Space observation_space =
        ReadSpace(instance.attr("observation_space"), "observation_space");
    if (observation_space.kind() != Space::Kind::kBox) {
      return InvalidArgumentError("python environment " + label +
                                  ": observation_space must be a Box");
    }
    Space action_space =
        ReadSpace(instance.attr("action_space"), "action_space");
    int max_steps = 0;
    if (py::hasattr(instance, "max_episode_steps") &&
        !instance.attr("max_episode_steps").is_none()) {
      max_steps = instance.attr("max_episode_steps").cast<int>();
    }
    const bool discrete = action_space.kind() == Space::Kind::kDiscrete;
    auto cls = std::shared_ptr<PythonClass>(
        new PythonClass{
            .cls = std::move(cls_object),
            .kwargs = std::move(kwargs),
            .label = label,
            .spec = {.name = source.class_name,
                     .observation_space = std::move(observation_space),
                     .action_space = std::move(action_space),
                     .configuration_space = ReadConfigurationSpace(
                         instance.attr("configuration_space")),
                     .max_episode_steps = max_steps},
            .discrete_action = discrete},
        DeleteUnderGil);
    auto made =
        std::make_unique<PythonConfMdp>(std::move(cls), std::move(instance));
    return std::unique_ptr<ConfMdp>(std::move(made));
  } catch (const std::exception& e) {
    return InvalidArgumentError("python environment " + label + ": " +
                                e.what());
  }
}

}  // namespace remps
