# The `remps` command: one library of its subcommands (tested here) and the
# executable that dispatches to them.
remps_library(NAME remps_commands
  SRCS demo.cc run_command.cc launcher.cc aggregate.cc plot.cc monitor_view.cc
       bus_file.cc monitor_command.cc model_commands.cc
       sweep_command.cc racing_sweep_command.cc scr_server_command.cc
  HDRS demo.h run_command.h launcher.h aggregate.h plot.h monitor_view.h
       bus_file.h monitor_command.h model_commands.h
       sweep_command.h racing_sweep_command.h scr_server_command.h
  DEPS remps_config remps_registry remps_rollout remps_runner remps_model
       remps_record remps_racing remps_scr remps_configurator_core
       remps_transport remps_transport_dds remps_cli spdlog::spdlog)
target_compile_definitions(remps_commands PRIVATE
  REMPS_DDS_PROFILES="${PROJECT_SOURCE_DIR}/deploy/dds/profiles.xml")

remps_binary(NAME remps
  SRCS remps_main.cc
  DEPS remps_commands)
# `remps run --actors N` starts these from its own directory.
add_dependencies(remps remps-learner remps-actor remps-configurator)

remps_test(NAME commands_test
  SRCS aggregate_test.cc run_command_test.cc monitor_view_test.cc plot_test.cc
       sweep_command_test.cc
  DEPS remps_commands)
