# The algorithm seam — what REMPS and every baseline implement — and the exact
# finite-CMDP tools several of them share. The baselines link this, not the
# REMPS core.
remps_library(NAME remps_learner_algorithm
  SRCS finite_tools.cc
  HDRS algorithm.h finite_tools.h
  DEPS remps::cmdp remps::policy remps::rollout remps::idl::proto)
