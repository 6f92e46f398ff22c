// The SCR environment's registration ("scr", config `environment { scr { ...
// } }`): its options from ScrConfig with the documented defaults.

#ifndef REMPS_COMMON_ENVIRONMENTS_SCR_SCR_ENVIRONMENT_REGISTRATION_H_
#define REMPS_COMMON_ENVIRONMENTS_SCR_SCR_ENVIRONMENT_REGISTRATION_H_

#include "common/scr/scr_environment.h"
#include "experiment.pb.h"

namespace remps {

ScrOptions ToScrOptions(const config::ScrConfig& scr);

}  // namespace remps

#endif  // REMPS_COMMON_ENVIRONMENTS_SCR_SCR_ENVIRONMENT_REGISTRATION_H_
