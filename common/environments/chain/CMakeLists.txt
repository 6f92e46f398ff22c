# The two-state configurable chain (common/cmdp/chain.h), thesis §5.1.
remps_environment(NAME chain
  SRCS chain_environment.cc
  HDRS chain_environment.h
  DEPS remps::cmdp remps::model remps::idl::proto)
