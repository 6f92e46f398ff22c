# The configurable cart-pole (common/cmdp/cartpole.h), thesis §5.2.
remps_environment(NAME cartpole
  SRCS cartpole_environment.cc
  HDRS cartpole_environment.h
  DEPS remps::cmdp remps::model remps::idl::proto)
