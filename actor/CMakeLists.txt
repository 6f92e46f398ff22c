remps_library(NAME remps_actor_core
  SRCS actor_core.cc actor_role.cc recording.cc
  HDRS actor_core.h actor_role.h recording.h
  DEPS remps_rollout remps_registry remps_transport remps_record)

remps_binary(NAME remps-actor
  SRCS actor_main.cc
  DEPS remps_actor_core remps_config remps_cli remps_transport_dds)

remps_test(NAME actor_core_test
  SRCS actor_core_test.cc recording_test.cc
  DEPS remps_actor_core remps_config)
