// The process's one embedded Python interpreter, started on first use (and
// never finalised: environments may hold Python objects until exit). It runs
// without Python's signal handlers, so SIGTERM and SIGINT stay the process's
// own, and the GIL is released between calls: every thread that calls into
// Python takes it with pybind11::gil_scoped_acquire.
//
// sys.path gains the directory of the `remps` Python package of this build, so
// an environment may import remps.spaces.

#ifndef REMPS_COMMON_PYTHON_HOST_PYTHON_INTERPRETER_H_
#define REMPS_COMMON_PYTHON_HOST_PYTHON_INTERPRETER_H_

#include "common/base/status.h"

namespace remps {

// Starts the interpreter unless it runs; fails naming what went wrong.
Status EnsurePythonInterpreter();

}  // namespace remps

#endif  // REMPS_COMMON_PYTHON_HOST_PYTHON_INTERPRETER_H_
