// The "python" environment: a Conf-MDP written in Python (a class in a module
// or a .py file), named in a config as
//
//   environment { registered {
//     name: "python"
//     options { key: "module" value: "my_envs/queue.py" }   # or a module name
//     options { key: "class" value: "Queue" }
//     params { key: "holding_cost" value: 0.2 }            # keyword arguments
//   } }
//
// Its parameters are not declared here: each is passed to the class's
// constructor as a keyword argument. The class's protocol is in
// docs/environments.md ("In Python").
//
// This library only registers the name and checks the options; making the
// environment needs a Python interpreter in the process, which
// common/python_host provides (it installs the maker at start-up). A program
// without it refuses to make one, naming the environment.

#ifndef REMPS_COMMON_ENVIRONMENTS_PYTHON_PYTHON_ENVIRONMENT_H_
#define REMPS_COMMON_ENVIRONMENTS_PYTHON_PYTHON_ENVIRONMENT_H_

#include <functional>
#include <map>
#include <memory>
#include <string>

#include "common/base/status.h"
#include "common/cmdp/conf_mdp.h"

namespace remps {

// Where a Python environment is, and the keyword arguments it is made with.
struct PythonEnvironmentSource {
  std::string module;      // a module name, or a path ending in .py
  std::string class_name;  // the class in it
  std::string path;        // a directory to search first (empty: none)
  std::map<std::string, double> params;
};

using PythonEnvironmentMaker = std::function<Result<std::unique_ptr<ConfMdp>>(
    const PythonEnvironmentSource&)>;

// Installs the maker "python" environments are made with (common/python_host
// does, at start-up). Returns true, for a static initialiser.
bool SetPythonEnvironmentMaker(PythonEnvironmentMaker maker);

}  // namespace remps

#endif  // REMPS_COMMON_ENVIRONMENTS_PYTHON_PYTHON_ENVIRONMENT_H_
