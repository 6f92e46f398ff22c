// `remps._remps`: the C++ side of the Python API (deploy/python/remps/ wraps
// it). Configs cross as JSON (protobuf's mapping of ExperimentConfig, field
// names as in idl/experiment.proto); every error is a ValueError whose message
// is remps's own.

#include <google/protobuf/text_format.h>
#include <google/protobuf/util/json_util.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <random>

#include "common/config/experiment_config.h"
#include "common/environment_registry/environment_registry.h"
#include "common/python_bindings/rng_binding.h"
#include "common/registry/registry.h"
#include "deploy/python/vector_env.h"
#include "learner/runner/checkpoint_io.h"

namespace py = pybind11;

namespace remps {
namespace {

template <typename T>
T OrRaise(Result<T> result) {
  if (!result) throw py::value_error(result.error().message());
  return std::move(*result);
}

void OrRaise(const Status& status) {
  if (!status) throw py::value_error(status.error().message());
}

template <typename Message>
Message FromJson(const std::string& json, const std::string& what) {
  Message message;
  const auto parsed =
      google::protobuf::util::JsonStringToMessage(json, &message);
  if (!parsed.ok()) {
    throw py::value_error(what + ": " + std::string(parsed.message()));
  }
  return message;
}

std::string ToJson(const google::protobuf::Message& message) {
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  std::string json;
  (void)google::protobuf::util::MessageToJsonString(message, &json, options);
  return json;
}

// A validated config from JSON, as the text format `remps run` reads.
std::string ConfigTextFromJson(const std::string& json) {
  const auto config = FromJson<config::ExperimentConfig>(json, "config");
  OrRaise(ValidateExperimentConfig(config));
  std::string text;
  google::protobuf::TextFormat::PrintToString(config, &text);
  return text;
}

// A config file's text (validated) as JSON.
std::string ConfigJsonFromText(const std::string& text) {
  const auto config = OrRaise(ParseExperimentConfig(text, "config"));
  OrRaise(ValidateExperimentConfig(config));
  return ToJson(config);
}

py::array_t<double> Array(std::span<const double> values) {
  return py::array_t<double>(static_cast<py::ssize_t>(values.size()),
                             values.data());
}

py::dict SpaceDict(const Space& space) {
  py::dict d;
  if (space.kind() == Space::Kind::kDiscrete) {
    d["kind"] = "discrete";
    d["n"] = space.num_values();
  } else {
    d["kind"] = "box";
    d["low"] = Array(space.low());
    d["high"] = Array(space.high());
  }
  return d;
}

py::dict ConfigurationSpaceDict(const ConfigurationSpace& space) {
  py::dict d;
  d["names"] = space.names;
  d["low"] = Array(space.low);
  d["high"] = Array(space.high);
  d["default"] = Array(space.default_value);
  if (!space.units.empty()) d["units"] = space.units;
  return d;
}

std::unique_ptr<ConfMdp> MakeFromJson(const std::string& env_json) {
  const auto env = FromJson<config::EnvironmentConfig>(env_json, "environment");
  return OrRaise(MakeEnvironment(env));
}

// One environment, stepped from Python.
class PyEnv {
 public:
  explicit PyEnv(const std::string& env_json) : env_(MakeFromJson(env_json)) {}

  const EnvSpec& spec() const { return env_->spec(); }

  // A seed starts the episode stream anew; without one the stream goes on
  // (and the first one is seeded from the operating system's entropy).
  py::array_t<double> Reset(std::optional<uint64_t> seed) {
    if (seed) {
      rng_.emplace(*seed);
    } else if (!rng_) {
      rng_.emplace((uint64_t{std::random_device{}()} << 32) ^
                   std::random_device{}());
    }
    py::array_t<double> obs(spec().observation_space.dim());
    env_->Reset(*rng_, {obs.mutable_data(), static_cast<size_t>(obs.size())});
    return obs;
  }

  py::tuple Step(const py::object& action) {
    if (!rng_) throw py::value_error("step() before reset()");
    const auto values =
        py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
            action);
    if (!values) throw py::value_error("action: not a number or an array");
    py::array_t<double> obs(spec().observation_space.dim());
    const StepOutcome outcome = OrRaise(CheckedStep(
        *env_, {values.data(), static_cast<size_t>(values.size())}, *rng_,
        {obs.mutable_data(), static_cast<size_t>(obs.size())}));
    OrRaise(env_->status());
    return py::make_tuple(obs, outcome.reward,
                          outcome.kind == StepKind::kTerminal,
                          outcome.kind == StepKind::kTimeLimit);
  }

  void Configure(const std::vector<double>& omega) {
    OrRaise(env_->Configure(omega));
  }

  ConfMdp& env() { return *env_; }

 private:
  std::unique_ptr<ConfMdp> env_;
  std::optional<Rng> rng_;
};

// A run's policy with the parameters of its last checkpoint, and the last
// configuration applied: what the run learnt, to act with.
class PyPolicy {
 public:
  PyPolicy(const std::string& run_dir, uint64_t seed) : rng_(seed) {
    const std::filesystem::path path =
        std::filesystem::path(run_dir) / "checkpoint.pb";
    if (!std::filesystem::exists(path)) {
      throw py::value_error("run directory '" + run_dir +
                            "' holds no checkpoint.pb (is it a run of remps "
                            "run, with one iteration done?)");
    }
    const state::Checkpoint checkpoint = OrRaise(ReadCheckpoint(path));
    config_ = checkpoint.config();
    env_ = OrRaise(MakeEnvironment(config_.environment()));
    policy_ =
        OrRaise(MakePolicy(config_.policy(), env_->spec(), config_.seed()));
    const std::vector<double> theta(checkpoint.theta().begin(),
                                    checkpoint.theta().end());
    OrRaise(policy_->SetParams(theta));
    omega_.assign(checkpoint.omega().begin(), checkpoint.omega().end());
    iterations_ = checkpoint.completed_iterations();
  }

  // A draw from π(·|obs): an int for a discrete action space, else an array.
  py::object Act(const py::object& observation) {
    const auto obs =
        py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
            observation);
    const EnvSpec& spec = env_->spec();
    const size_t dim = spec.observation_space.dim();
    if (!obs || static_cast<size_t>(obs.size()) != dim) {
      throw py::value_error("observation: expected " + std::to_string(dim) +
                            " numbers" +
                            (obs ? ", got " + std::to_string(obs.size()) : ""));
    }
    std::vector<double> action(spec.action_space.dim());
    (void)policy_->Sample({obs.data(), dim}, rng_, action);
    if (spec.action_space.kind() == Space::Kind::kDiscrete)
      return py::int_(static_cast<long>(action[0]));
    return Array(action);
  }

  const EnvSpec& spec() const { return env_->spec(); }
  const Policy& policy() const { return *policy_; }
  const std::vector<double>& omega() const { return omega_; }
  uint64_t iterations() const { return iterations_; }
  std::string environment_json() const { return ToJson(config_.environment()); }

 private:
  config::ExperimentConfig config_;
  std::unique_ptr<ConfMdp> env_;  // for its spec
  std::unique_ptr<Policy> policy_;
  std::vector<double> omega_;
  uint64_t iterations_ = 0;
  Rng rng_;
};

class PyVectorEnv {
 public:
  PyVectorEnv(const std::string& env_json, int num_envs, uint64_t seed,
              int threads) {
    const std::unique_ptr<ConfMdp> prototype = MakeFromJson(env_json);
    envs_ = OrRaise(VectorEnv::Create(*prototype, num_envs, seed, threads));
    const auto n = static_cast<py::ssize_t>(num_envs);
    const auto dim =
        static_cast<py::ssize_t>(envs_->spec().observation_space.dim());
    final_observations_ = py::array_t<double>({n, dim});
    std::fill_n(final_observations_.mutable_data(), n * dim, 0.0);
  }

  py::array_t<double> Reset(std::optional<uint64_t> seed) {
    py::array_t<double> obs(
        {static_cast<py::ssize_t>(envs_->num_envs()),
         static_cast<py::ssize_t>(envs_->spec().observation_space.dim())});
    envs_->Reset({obs.mutable_data(), static_cast<size_t>(obs.size())}, seed);
    return obs;
  }

  py::tuple Step(const py::object& actions_object) {
    const auto actions =
        py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
            actions_object);
    const size_t n = envs_->num_envs();
    const size_t action_dim = envs_->spec().action_space.dim();
    if (!actions || static_cast<size_t>(actions.size()) != n * action_dim) {
      throw py::value_error(
          "actions: expected " + std::to_string(n) + " × " +
          std::to_string(action_dim) + " numbers" +
          (actions ? ", got " + std::to_string(actions.size()) : ""));
    }
    const auto dim =
        static_cast<py::ssize_t>(envs_->spec().observation_space.dim());
    const auto rows = static_cast<py::ssize_t>(n);
    py::array_t<double> obs({rows, dim});
    py::array_t<double> rewards(rows);
    py::array_t<bool> terminated(rows), truncated(rows);
    const VectorStepOutput out{
        .observations = {obs.mutable_data(), static_cast<size_t>(obs.size())},
        .rewards = {rewards.mutable_data(), n},
        .terminated = {reinterpret_cast<uint8_t*>(terminated.mutable_data()),
                       n},
        .truncated = {reinterpret_cast<uint8_t*>(truncated.mutable_data()), n},
        .final_observations = {
            final_observations_.mutable_data(),
            static_cast<size_t>(final_observations_.size())}};
    const std::span<const double> action_values(
        actions.data(), static_cast<size_t>(actions.size()));
    Status stepped = OkStatus();
    {
      py::gil_scoped_release release;
      stepped = envs_->Step(action_values, out);
    }
    OrRaise(stepped);
    return py::make_tuple(obs, rewards, terminated, truncated);
  }

  void Configure(const std::vector<double>& omega) {
    OrRaise(envs_->Configure(omega));
  }

  const VectorEnv& envs() const { return *envs_; }
  py::array_t<double> final_observations() const { return final_observations_; }

 private:
  std::unique_ptr<VectorEnv> envs_;
  py::array_t<double> final_observations_;
};

}  // namespace
}  // namespace remps

PYBIND11_MODULE(_remps, m) {
  using namespace remps;
  m.doc() = "remps's C++ core for the remps Python package";
  DefineRngClass(m);
  m.def("config_text_from_json", &ConfigTextFromJson, py::arg("json"));
  m.def("config_json_from_text", &ConfigJsonFromText, py::arg("text"));
  m.def("environment_names", &RegisteredEnvironmentNames);
  m.def("bin_dir", [] { return std::string(REMPS_BIN_DIR); });

  py::class_<PyEnv>(m, "Env")
      .def(py::init<const std::string&>(), py::arg("environment_json"))
      .def("reset", &PyEnv::Reset, py::arg("seed") = py::none())
      .def("step", &PyEnv::Step, py::arg("action"))
      .def("configure", &PyEnv::Configure, py::arg("omega"))
      .def_property_readonly("name",
                             [](const PyEnv& e) { return e.spec().name; })
      .def_property_readonly(
          "observation_space",
          [](const PyEnv& e) { return SpaceDict(e.spec().observation_space); })
      .def_property_readonly(
          "action_space",
          [](const PyEnv& e) { return SpaceDict(e.spec().action_space); })
      .def_property_readonly(
          "configuration_space",
          [](const PyEnv& e) {
            return ConfigurationSpaceDict(e.spec().configuration_space);
          })
      .def_property_readonly(
          "max_episode_steps",
          [](const PyEnv& e) { return e.spec().max_episode_steps; })
      .def_property_readonly(
          "omega", [](PyEnv& e) { return Array(e.env().configuration()); });

  py::class_<PyPolicy>(m, "Policy")
      .def(py::init<const std::string&, uint64_t>(), py::arg("run_dir"),
           py::arg("seed") = 1)
      .def("act", &PyPolicy::Act, py::arg("observation"))
      .def_property_readonly(
          "theta", [](const PyPolicy& p) { return Array(p.policy().params()); })
      .def_property_readonly("omega",
                             [](const PyPolicy& p) { return Array(p.omega()); })
      .def_property_readonly("iterations", &PyPolicy::iterations)
      .def_property_readonly("environment_json", &PyPolicy::environment_json)
      .def_property_readonly("observation_space",
                             [](const PyPolicy& p) {
                               return SpaceDict(p.spec().observation_space);
                             })
      .def_property_readonly(
          "action_space",
          [](const PyPolicy& p) { return SpaceDict(p.spec().action_space); })
      .def_property_readonly("configuration_space", [](const PyPolicy& p) {
        return ConfigurationSpaceDict(p.spec().configuration_space);
      });

  py::class_<PyVectorEnv>(m, "VectorEnv")
      .def(py::init<const std::string&, int, uint64_t, int>(),
           py::arg("environment_json"), py::arg("num_envs"),
           py::arg("seed") = 1, py::arg("threads") = 1)
      .def("reset", &PyVectorEnv::Reset, py::arg("seed") = py::none())
      .def("step", &PyVectorEnv::Step, py::arg("actions"))
      .def("configure", &PyVectorEnv::Configure, py::arg("omega"))
      .def_property_readonly(
          "num_envs", [](const PyVectorEnv& v) { return v.envs().num_envs(); })
      .def_property_readonly("final_observations",
                             &PyVectorEnv::final_observations)
      .def_property_readonly(
          "observation_space",
          [](const PyVectorEnv& v) {
            return SpaceDict(v.envs().spec().observation_space);
          })
      .def_property_readonly("action_space", [](const PyVectorEnv& v) {
        return SpaceDict(v.envs().spec().action_space);
      });
}
