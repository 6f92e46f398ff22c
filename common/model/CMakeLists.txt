remps_library(NAME remps_model
  SRCS transition_model.cc chain_model.cc cartpole_model.cc
       gaussian_mlp_model.cc model_fitting.cc
  HDRS transition_model.h chain_model.h cartpole_model.h
       gaussian_mlp_model.h model_fitting.h
  DEPS remps::cmdp remps::math remps::idl::proto)

remps_test(NAME model_test
  SRCS chain_model_test.cc cartpole_model_test.cc gaussian_mlp_model_test.cc
  DEPS remps::model)
