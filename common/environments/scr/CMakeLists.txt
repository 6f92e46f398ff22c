# The racing task simulated by another process over TORCS's SCR protocol
# (common/scr/scr_environment.h).
remps_environment(NAME scr
  SRCS scr_environment_registration.cc
  HDRS scr_environment_registration.h
  DEPS remps::scr remps::idl::proto)
