#include "learner/runner/transport_stats_writer.h"

#include <fmt/format.h>

namespace remps {
namespace {

constexpr char kStatusHeader[] =
    "iteration,collection_s,optimisation_s,projection_s,publication_s,wall_s,"
    "ingest_per_second,live_actors,late_batches,rejected_batches,"
    "projection_evaluations";
constexpr char kActorsHeader[] =
    "iteration,actor_id,live,transitions,episodes,transitions_per_second,"
    "idle_share,policy_version,configuration_version,last_seen_s";

Result<std::ofstream> OpenCsv(const std::filesystem::path& path,
                              const char* header, bool append) {
  const bool fresh = !append || !std::filesystem::exists(path);
  std::ofstream out(path, fresh ? std::ios::trunc : std::ios::app);
  if (!out) return IoError("cannot open '" + path.string() + "' for writing");
  if (fresh) out << header << "\n" << std::flush;
  return out;
}

}  // namespace

Result<TransportStatsWriter> TransportStatsWriter::Open(
    const std::filesystem::path& run_dir, bool append) {
  REMPS_ASSIGN_OR_RETURN(std::ofstream status, OpenCsv(run_dir / "status.csv",
                                                       kStatusHeader, append));
  REMPS_ASSIGN_OR_RETURN(std::ofstream actors, OpenCsv(run_dir / "actors.csv",
                                                       kActorsHeader, append));
  return TransportStatsWriter(std::move(status), std::move(actors));
}

Status TransportStatsWriter::Write(const IterationStats& t,
                                   const TransportStats& f) {
  status_ << fmt::format(
                 "{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.0f},{},{},{},{}\n",
                 t.iteration, t.collection_s, t.optimisation_s, t.projection_s,
                 f.publication_s, t.wall_s, f.ingest_per_second, f.live_actors,
                 f.late_batches, f.rejected_batches, t.projection_evaluations)
          << std::flush;
  for (const ActorStats& a : f.actors) {
    actors_ << fmt::format(
        "{},{},{},{},{},{:.0f},{:.4f},{},{},{:.3f}\n", t.iteration, a.actor_id,
        a.live ? 1 : 0, a.transitions, a.episodes, a.transitions_per_second,
        a.idle_share, a.policy_version, a.configuration_version, a.last_seen_s);
  }
  actors_ << std::flush;
  if (!status_ || !actors_)
    return IoError("writing status.csv or actors.csv failed (disk full?)");
  return OkStatus();
}

}  // namespace remps
