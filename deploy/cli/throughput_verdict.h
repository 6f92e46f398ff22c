// What bounds a distributed run's throughput, from its last iteration's time
// split: simulation (the actors busy while the learner collects), transport
// (the learner collecting while the actors sit idle), publication (proposing
// ω, waiting for the configurator, publishing θ), the optimisation or the
// projection — in a line an operator can act on ("more actors would not
// help"). Shared by `remps monitor`'s live view and its view of a finished
// run.

#ifndef REMPS_DEPLOY_CLI_THROUGHPUT_VERDICT_H_
#define REMPS_DEPLOY_CLI_THROUGHPUT_VERDICT_H_

#include <string>

namespace remps {

struct IterationSplit {
  double collection_s = 0;  // publication included
  double publication_s = 0;
  double optimisation_s = 0;
  double projection_s = 0;
  // Of the collection after publication, the share the actors spent
  // simulating: the learner's ingest rate over the sum of the actors' busy
  // rates (1 when every actor simulated all the time). NaN if unknown.
  double simulating_share = 0;
  // Seconds the learner has been waiting for the configurator now (0: not).
  double waiting_for_configurator_s = 0;
};

// The shares of one iteration's wall time ("simulation 8%  transport 1%
// publication 0%  optimisation 4%  projection 87%").
std::string StageShares(const IterationSplit& split);

// One line: what bounds throughput and whether more actors would help.
std::string ThroughputVerdict(const IterationSplit& split);

}  // namespace remps

#endif  // REMPS_DEPLOY_CLI_THROUGHPUT_VERDICT_H_
