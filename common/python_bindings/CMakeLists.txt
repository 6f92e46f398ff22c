# Bindings shared by the `remps` Python module and the embedded interpreter of
# common/python_host (header-only: each side compiles them into its own module).
remps_library(NAME remps_python_bindings
  HDRS rng_binding.h
  DEPS remps::base pybind11::headers)
