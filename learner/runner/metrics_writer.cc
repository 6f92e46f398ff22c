#include "learner/runner/metrics_writer.h"

#include <spdlog/fmt/fmt.h>

#include <cmath>
#include <cstdio>

#include "common/base/file_io.h"

namespace remps {
namespace {

std::string Cell(double value, const char* format = "%.12g") {
  if (!std::isfinite(value))
    return std::isinf(value) ? (value > 0 ? "inf" : "-inf") : "";
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

}  // namespace

std::string MetricsWriter::Header(int theta_dim, int omega_dim) {
  std::string header =
      "iteration,samples,episodes,return_mean,length_mean,reward_mean,j_exact,"
      "primal,eta,"
      "kl,ess";
  if (theta_dim > kMaxThetaColumns) {
    header += ",theta_norm";
  } else {
    for (int i = 0; i < theta_dim; ++i) header += ",theta_" + std::to_string(i);
  }
  for (int i = 0; i < omega_dim; ++i) header += ",omega_" + std::to_string(i);
  return header + ",collection_s,optimisation_s,projection_s,wall_s";
}

Result<MetricsWriter> MetricsWriter::Open(const std::filesystem::path& path,
                                          int theta_dim, int omega_dim,
                                          bool append) {
  std::ofstream out(path, append ? std::ios::app : std::ios::trunc);
  if (!out) return IoError("cannot open '" + path.string() + "' for writing");
  if (!append) out << Header(theta_dim, omega_dim) << "\n" << std::flush;
  return MetricsWriter(std::move(out), theta_dim, omega_dim);
}

Status MetricsWriter::Write(const MetricsRow& row) {
  if (static_cast<int>(row.theta.size()) != theta_dim_ ||
      static_cast<int>(row.omega.size()) != omega_dim_) {
    return InvalidArgumentError(
        "metrics row has the wrong number of parameters");
  }
  // Cells are appended one by one (g++ 12 warns falsely on long chains of
  // operator+).
  std::string line = std::to_string(row.iteration);
  const auto add = [&line](const std::string& cell) {
    line.push_back(',');
    line.append(cell);
  };
  add(std::to_string(row.samples));
  add(std::to_string(row.episodes));
  add(Cell(row.return_mean));
  add(Cell(row.length_mean));
  add(Cell(row.reward_mean));
  add(row.j_exact ? Cell(*row.j_exact) : "");
  add(Cell(row.primal));
  add(Cell(row.eta));
  add(Cell(row.kl));
  add(Cell(row.ess));
  if (theta_dim_ > kMaxThetaColumns) {
    double norm = 0;
    for (double t : row.theta) norm += t * t;
    add(Cell(std::sqrt(norm), "%.17g"));
  } else {
    for (double t : row.theta) add(Cell(t, "%.17g"));
  }
  for (double w : row.omega) add(Cell(w, "%.17g"));
  add(Cell(row.collection_s, "%.6f"));
  add(Cell(row.optimisation_s, "%.6f"));
  add(Cell(row.projection_s, "%.6f"));
  add(Cell(row.wall_s, "%.6f"));
  out_ << line << "\n" << std::flush;
  if (!out_) return IoError("writing metrics failed (disk full?)");
  return OkStatus();
}

Status WriteConfigurationColumns(const std::filesystem::path& dir,
                                 const ConfigurationSpace& space) {
  // Shortest round-trip numbers: 0.8, not 0.80000000000000004.
  std::string text = "column,name,unit,low,high,default\n";
  for (int k = 0; k < space.dim(); ++k) {
    const std::string unit =
        static_cast<size_t>(k) < space.units.size() ? space.units[k] : "";
    text += fmt::format("omega_{},{},{},{},{},{}\n", k, space.names[k], unit,
                        space.low[k], space.high[k], space.default_value[k]);
  }
  return WriteFileAtomically(dir / kConfigurationColumnsFile, text);
}

}  // namespace remps
