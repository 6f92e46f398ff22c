remps_library(NAME remps_configurator_core
  SRCS configuration_policy.cc approval_box.cc configuration_history.cc
       configurator_role.cc
  HDRS configuration_policy.h approval_box.h configuration_history.h
       configurator_role.h
  DEPS remps_cmdp remps_transport remps_idl_proto)

remps_test(NAME configurator_test
  SRCS configuration_policy_test.cc approval_box_test.cc
  DEPS remps_configurator_core)

remps_binary(NAME remps-configurator
  SRCS configurator_main.cc
  DEPS remps_configurator_core remps_config remps_registry remps_cli
       remps_transport_dds)
