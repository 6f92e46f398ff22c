remps_library(NAME remps_cmdp
  SRCS space.cc conf_mdp.cc finite_cmdp.cc chain.cc cartpole.cc
  HDRS space.h conf_mdp.h finite_cmdp.h chain.h cartpole.h
  DEPS remps::math Eigen3::Eigen)

remps_test(NAME cmdp_test
  SRCS space_test.cc finite_cmdp_test.cc chain_test.cc cartpole_test.cc
  DEPS remps::cmdp)
