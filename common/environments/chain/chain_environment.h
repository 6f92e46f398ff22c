// The chain's registration ("chain", config `environment { chain { ... } }`):
// its parameters from ChainConfig with the documented defaults.

#ifndef REMPS_COMMON_ENVIRONMENTS_CHAIN_CHAIN_ENVIRONMENT_H_
#define REMPS_COMMON_ENVIRONMENTS_CHAIN_CHAIN_ENVIRONMENT_H_

#include "common/cmdp/chain.h"
#include "experiment.pb.h"

namespace remps {

ChainParams ToChainParams(const config::ChainConfig& chain);

}  // namespace remps

#endif  // REMPS_COMMON_ENVIRONMENTS_CHAIN_CHAIN_ENVIRONMENT_H_
