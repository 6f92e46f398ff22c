remps_library(NAME remps_configurator
  SRCS configuration_policy.cc approval_box.cc configuration_history.cc
       configurator_role.cc
  HDRS configuration_policy.h approval_box.h configuration_history.h
       configurator_role.h
  DEPS remps::cmdp remps::transport remps::idl::proto)

remps_test(NAME configurator_test
  SRCS configuration_policy_test.cc approval_box_test.cc
       configurator_role_test.cc
  DEPS remps::configurator)

remps_binary(NAME remps-configurator
  SRCS configurator_main.cc
  DEPS remps::configurator remps::config remps::registry remps::cli
       remps::transport::dds)
