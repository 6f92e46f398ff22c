# Every folder here is one registered environment (remps_environment() in its
# CMakeLists.txt); a new folder is found without a change anywhere else.
# remps::environments links them all, whole, into the programs that use it.
file(GLOB environment_lists CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(list ${environment_lists})
  get_filename_component(dir ${list} DIRECTORY)
  add_subdirectory(${dir})
endforeach()

get_property(environment_targets GLOBAL PROPERTY REMPS_ENVIRONMENT_TARGETS)
add_library(remps_environments INTERFACE)
foreach(target ${environment_targets})
  target_link_libraries(remps_environments INTERFACE
                        "$<LINK_LIBRARY:WHOLE_ARCHIVE,${target}>")
endforeach()
add_library(remps::environments ALIAS remps_environments)

remps_test(NAME environment_registry_test
  SRCS environment_registry_test.cc
  DEPS remps::environments remps::registry)
