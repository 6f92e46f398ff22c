# The `remps` command: one library of its subcommands (tested here) and the
# executable that dispatches to them.
remps_library(NAME remps_deploy_cli
  SRCS config_command.cc demo.cc run_command.cc launcher.cc aggregate.cc plot.cc monitor_view.cc
       throughput_verdict.cc csv_table.cc finished_run_view.cc
       security_command.cc environments_command.cc torcs_sweep_command.cc
       setup_sweep_options.cc
       monitor_command.cc model_commands.cc
       sweep_command.cc racing_sweep_command.cc scr_server_command.cc
  HDRS config_command.h demo.h run_command.h launcher.h aggregate.h plot.h monitor_view.h
       throughput_verdict.h csv_table.h finished_run_view.h
       security_command.h human_number.h environments_command.h
       torcs_sweep_command.h setup_sweep_options.h
       monitor_command.h model_commands.h
       sweep_command.h racing_sweep_command.h scr_server_command.h
  DEPS remps::config remps::registry remps::rollout remps::learner::runner remps::model
       remps::record remps::racing remps::scr remps::torcs remps::configurator
       remps::transport remps::transport::dds remps::cli remps::deploy::monitoring
       spdlog::spdlog)

remps_binary(NAME remps
  SRCS remps_main.cc
  DEPS remps::deploy::cli)
# `remps run --actors N` starts these from its own directory.
add_dependencies(remps remps-learner remps-actor remps-configurator)

remps_test(NAME commands_test
  SRCS aggregate_test.cc run_command_test.cc monitor_view_test.cc plot_test.cc
       sweep_command_test.cc environments_command_test.cc
       setup_sweep_options_test.cc
  DEPS remps::deploy::cli)
