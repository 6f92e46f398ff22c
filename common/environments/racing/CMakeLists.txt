# The car-setup driving task (common/racing/racing_cmdp.h), thesis §5.3.
remps_environment(NAME racing
  SRCS racing_environment.cc
  DEPS remps::racing remps::idl::proto)
