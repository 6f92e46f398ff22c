// The cart-pole's registration ("cartpole", config `environment { cartpole {
// ... } }`): its parameters from CartPoleConfig with the documented defaults.

#ifndef REMPS_COMMON_ENVIRONMENTS_CARTPOLE_CARTPOLE_ENVIRONMENT_H_
#define REMPS_COMMON_ENVIRONMENTS_CARTPOLE_CARTPOLE_ENVIRONMENT_H_

#include "common/cmdp/cartpole.h"
#include "experiment.pb.h"

namespace remps {

CartPoleParams ToCartPoleParams(const config::CartPoleConfig& cartpole);

}  // namespace remps

#endif  // REMPS_COMMON_ENVIRONMENTS_CARTPOLE_CARTPOLE_ENVIRONMENT_H_
