remps_library(NAME remps_actor
  SRCS actor_core.cc actor_role.cc actor_worker_pool.cc actor_id_grant.cc
       join_health.cc recording.cc
  HDRS actor_core.h actor_role.h actor_worker_pool.h actor_id_grant.h
       join_health.h recording.h
  DEPS remps::rollout remps::registry remps::transport remps::record)

remps_binary(NAME remps-actor
  SRCS actor_main.cc
  DEPS remps::actor remps::config remps::cli remps::transport::dds)

remps_test(NAME actor_core_test
  SRCS actor_core_test.cc actor_worker_pool_test.cc actor_session_test.cc
       join_health_test.cc recording_test.cc
  DEPS remps::actor remps::config)
