# The worked example of docs/environments.md "Adding your own Conf-MDP": a
# service queue whose service rate is the configuration. This file and the two
# sources beside it are all it takes.
remps_environment(NAME queue
  SRCS queue_cmdp.cc queue_registration.cc
  HDRS queue_cmdp.h
  DEPS remps::cmdp)

remps_test(NAME queue_test
  SRCS queue_cmdp_test.cc
  DEPS remps::environments remps::registry remps::rollout remps::policy)
