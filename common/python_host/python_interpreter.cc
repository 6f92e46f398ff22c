#include "common/python_host/python_interpreter.h"

#include <pybind11/embed.h>

#include <mutex>

namespace py = pybind11;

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
      // The embedded module (embedded_module.cc) that defines the Rng view.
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
