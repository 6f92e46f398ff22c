# The host of environments written in Python (common/environments/python).
# Linked whole, it installs the maker of "python" environments: into every
# executable (remps_binary, with the embedded interpreter and its module,
# remps_python_host_embedded) and into the `remps` Python module, which runs
# inside a Python already and so hosts them in the user's interpreter.
remps_library(NAME remps_python_host
  SRCS python_conf_mdp.cc python_interpreter.cc host_registration.cc
  HDRS python_conf_mdp.h python_interpreter.h
  DEPS remps::cmdp remps::environment::registry remps::environments
       remps::python::bindings
  PRIVATE_DEPS pybind11::pybind11)

# What only an executable needs: libpython and the `remps_host` module.
remps_library(NAME remps_python_host_embedded
  SRCS embedded_module.cc
  DEPS remps::python::bindings pybind11::embed)
target_compile_definitions(remps_python_host PRIVATE
  REMPS_PYTHON_PACKAGE_DIR="${PROJECT_BINARY_DIR}/python")

remps_benchmark(NAME python_env_benchmark
  SRCS python_env_benchmark.cc
  DEPS remps::registry remps::rollout remps::policy
       "$<LINK_LIBRARY:WHOLE_ARCHIVE,remps_python_host>"
       "$<LINK_LIBRARY:WHOLE_ARCHIVE,remps_python_host_embedded>")
if(TARGET python_env_benchmark)
  target_compile_definitions(python_env_benchmark PRIVATE
    REMPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
