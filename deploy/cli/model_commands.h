// The launcher's learned-model commands (thesis §5.2;
// docs/results-cartpole.md):
//
//   remps collect CONFIG --out DIR [--transitions N] [--actors K]
//                 [--omega-range LO:HI] [--seed S] [--set field=value]...
//       K remps-actor processes in recording mode (actor/recording.h) write
//       DIR/actor-<k>.rec, N transitions in all (default 200 000), under the
//       config's initial policy and configurations drawn uniformly from the
//       range (default: the configuration space).
//   remps fit DATA... --out MODEL [--hidden W,W|none] [--epochs N]
//             [--batch-size N] [--learning-rate X] [--held-out F] [--seed S]
//             [--input auto|force|state-action-configuration]
//       fits a diagonal Gaussian MLP model (common/model/model_fitting.h) to
//       the recordings (files, or directories of *.rec files) with a progress
//       line per epoch, and writes it for model.learned_model_path.
//   remps evaluate MODEL DATA... [--exact CONFIG]
//       the model's mean log-likelihood per transition and mean ω-score (with
//       its standard error) on the recordings, and with --exact those of
//       CONFIG's exact model on the same data. MODEL may be the directory of a
//       run that refits its model: the model in force at its checkpoint.
//
// Each returns the process exit status: 0, 2 for bad usage or input, 1 for a
// failure while running, 130 when interrupted.

#ifndef REMPS_DEPLOY_CLI_MODEL_COMMANDS_H_
#define REMPS_DEPLOY_CLI_MODEL_COMMANDS_H_

#include <string>
#include <vector>

namespace remps {

int CollectCommand(const std::vector<std::string>& args);
int FitCommand(const std::vector<std::string>& args);
int EvaluateCommand(const std::vector<std::string>& args);

}  // namespace remps

#endif  // REMPS_DEPLOY_CLI_MODEL_COMMANDS_H_
