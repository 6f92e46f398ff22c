# The embedded Python interpreter that runs environments written in Python
# (common/environments/python). Every executable links it whole
# (remps_binary), which installs the maker of "python" environments; the
# `remps` Python module does not (it runs inside a Python already).
remps_library(NAME remps_python_host
  SRCS python_conf_mdp.cc python_interpreter.cc host_registration.cc
  HDRS python_conf_mdp.h python_interpreter.h
  DEPS remps::cmdp remps::environment::registry remps::environments
       remps::python::bindings
  PRIVATE_DEPS pybind11::embed)
target_compile_definitions(remps_python_host PRIVATE
  REMPS_PYTHON_PACKAGE_DIR="${PROJECT_BINARY_DIR}/python")

remps_benchmark(NAME python_env_benchmark
  SRCS python_env_benchmark.cc
  DEPS remps::registry remps::rollout remps::policy
       "$<LINK_LIBRARY:WHOLE_ARCHIVE,remps_python_host>")
if(TARGET python_env_benchmark)
  target_compile_definitions(python_env_benchmark PRIVATE
    REMPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
