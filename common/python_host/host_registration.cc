// Installs the maker of "python" environments in every program that links
// this library (whole, so that this initialiser runs).

#include "common/environments/python/python_environment.h"
#include "common/python_host/python_conf_mdp.h"

namespace remps {
namespace {

[[maybe_unused]] const bool kInstalled =
    SetPythonEnvironmentMaker(MakePythonConfMdp);

}  // namespace
}  // namespace remps
