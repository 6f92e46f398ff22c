# The `remps` Python package: the pure-Python part (remps/) and its C++ core,
# the extension module remps._remps. The build tree's package is
# build/python/remps (PYTHONPATH=build/python); a package installs it into
# Debian's /usr/lib/python3/dist-packages.
pybind11_add_module(remps_python_module MODULE
  remps_module.cc vector_env.cc vector_env.h
  $<TARGET_OBJECTS:remps_cpu_level_guard>)
set_target_properties(remps_python_module PROPERTIES
  OUTPUT_NAME _remps
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/remps)
target_include_directories(remps_python_module PRIVATE ${PROJECT_SOURCE_DIR})
# The host of Python environments, whole (it installs their maker): a Python
# environment steps in the user's own interpreter.
target_link_libraries(remps_python_module PRIVATE
  remps::registry remps::config remps::python::bindings remps::base
  remps::learner::runner protobuf::libprotobuf
  "$<LINK_LIBRARY:WHOLE_ARCHIVE,remps_python_host>")
target_compile_options(remps_python_module PRIVATE ${REMPS_WARNINGS})
target_compile_definitions(remps_python_module PRIVATE
  REMPS_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
# `remps run` and its roles, which remps.run() starts.
add_dependencies(remps_python_module remps remps-learner remps-actor
                 remps-configurator)

file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/python/remps)
file(GLOB package_sources CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/remps/*.py)
foreach(source ${package_sources})
  get_filename_component(name ${source} NAME)
  file(CREATE_LINK ${source} ${PROJECT_BINARY_DIR}/python/remps/${name}
       SYMBOLIC)
endforeach()

# pip's view of the same directory (a venv or another Python 3.11 installs it
# from the build tree, offline).
configure_file(pyproject.toml.in ${PROJECT_BINARY_DIR}/python/pyproject.toml
               @ONLY)
configure_file(setup.py.in ${PROJECT_BINARY_DIR}/python/setup.py COPYONLY)

install(FILES ${package_sources}
        DESTINATION lib/python3/dist-packages/remps)
install(TARGETS remps_python_module
        LIBRARY DESTINATION lib/python3/dist-packages/remps)

# The Python tests, with Debian's interpreter and the build tree's package.
if(REMPS_BUILD_TESTS)
  file(GLOB python_tests CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test ${python_tests})
    get_filename_component(name ${test} NAME_WE)
    add_test(NAME python.${name}
             COMMAND ${Python_EXECUTABLE} -m unittest -v ${name}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    # Serial, as the C++ tests that start remps processes are.
    set_tests_properties(python.${name} PROPERTIES
      TIMEOUT 240 RUN_SERIAL TRUE
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
