remps_library(NAME remps_model
  SRCS transition_model.cc chain_model.cc cartpole_model.cc
  HDRS transition_model.h chain_model.h cartpole_model.h
  DEPS remps_cmdp)

remps_test(NAME model_test
  SRCS chain_model_test.cc cartpole_model_test.cc
  DEPS remps_model)
