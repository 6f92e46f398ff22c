remps_library(NAME remps_demo
  SRCS demo.cc
  HDRS demo.h
  DEPS remps_config remps_registry remps_rollout)

remps_library(NAME remps_run_command
  SRCS run_command.cc launcher.cc
  HDRS run_command.h launcher.h
  DEPS remps_config remps_runner remps_monitor_view)
target_compile_definitions(remps_run_command PRIVATE
  REMPS_DDS_PROFILES="${PROJECT_SOURCE_DIR}/deploy/dds/profiles.xml")

remps_library(NAME remps_aggregate
  SRCS aggregate.cc plot.cc
  HDRS aggregate.h plot.h
  DEPS remps_cmdp)

remps_library(NAME remps_monitor_view
  SRCS monitor_view.cc bus_file.cc
  HDRS monitor_view.h bus_file.h
  DEPS remps_transport spdlog::spdlog)

# `remps monitor` and `remps approve` (the only launcher code that sees DDS).
remps_library(NAME remps_monitor_command
  SRCS monitor_command.cc
  HDRS monitor_command.h
  DEPS remps_monitor_view remps_transport_dds remps_configurator_core remps_cli)

# `remps collect`, `remps fit`, `remps evaluate`, `remps sweep`,
# `remps racing-sweep`, `remps scr-server`.
remps_library(NAME remps_model_commands
  SRCS model_commands.cc command_flags.cc sweep_command.cc
       racing_sweep_command.cc scr_server_command.cc
  HDRS model_commands.h command_flags.h sweep_command.h racing_sweep_command.h
       scr_server_command.h
  DEPS remps_run_command remps_model remps_record remps_registry remps_aggregate
       remps_racing remps_scr)

remps_binary(NAME remps
  SRCS remps_main.cc
  DEPS remps_demo remps_run_command remps_aggregate remps_monitor_command
       remps_model_commands)
# `remps run --actors N` starts these from its own directory.
add_dependencies(remps remps-learner remps-actor remps-configurator)

remps_test(NAME deploy_test
  SRCS aggregate_test.cc run_command_test.cc monitor_view_test.cc plot_test.cc
       command_flags_test.cc sweep_command_test.cc
  DEPS remps_aggregate remps_run_command remps_monitor_view remps_model_commands)

if(REMPS_BUILD_TESTS)
  add_test(NAME TransportBoundary.TheTreeKeepsFastDdsInsideItsAdapter
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_transport_boundary.sh ${PROJECT_SOURCE_DIR})
  add_test(NAME TransportBoundary.EachKindOfLeakIsCaught
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_transport_boundary_test.sh)
endif()
