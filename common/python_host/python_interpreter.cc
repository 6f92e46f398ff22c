#include "common/python_host/python_interpreter.h"

#include <pybind11/embed.h>

#include <mutex>

#include "common/python_bindings/rng_binding.h"

namespace py = pybind11;

// The module environments hosted here see as `remps_host` (the host points
// each environment's np_random, an Rng view, at the episode's stream).
PYBIND11_EMBEDDED_MODULE(remps_host, m) { remps::DefineRngClass(m); }

namespace remps {
namespace {

Status Start() {
  if (Py_IsInitialized()) return OkStatus();  // inside a Python already
  try {
    py::initialize_interpreter(/*init_signal_handlers=*/false);
    {
      py::module_ sys = py::module_::import("sys");
#ifdef REMPS_PYTHON_PACKAGE_DIR
      sys.attr("path").attr("append")(REMPS_PYTHON_PACKAGE_DIR);
#endif
      py::module_::import("remps_host");
    }
    // Release the GIL this thread holds after start-up; callers take it.
    PyEval_SaveThread();
  } catch (const std::exception& e) {
    return FailedPreconditionError(
        std::string("cannot start the embedded Python interpreter: ") +
        e.what());
  }
  return OkStatus();
}

}  // namespace

Status EnsurePythonInterpreter() {
  static std::once_flag once;
  static Status* started = nullptr;
  std::call_once(once, [] { started = new Status(Start()); });
  return *started;
}

}  // namespace remps
