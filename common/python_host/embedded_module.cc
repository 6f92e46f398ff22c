// The module that environments hosted by an executable see as `remps_host`:
// it defines the Rng view the host points each environment's np_random at.
// Only executables link it (remps_python_host_embedded): pybind11 can add an
// embedded module only before the interpreter starts, and the `remps` Python
// module, which runs inside a Python already, defines the class itself.

#include <pybind11/embed.h>

#include "common/python_bindings/rng_binding.h"

PYBIND11_EMBEDDED_MODULE(remps_host, m) { remps::DefineRngClass(m); }
