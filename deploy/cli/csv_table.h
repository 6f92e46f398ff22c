// The CSV files of a run directory (metrics.csv, status.csv, actors.csv) as a
// table of named columns. One rule for malformed input, shared by every
// command that reads them: a row without exactly the header's cells is
// refused, naming the file and the line.

#ifndef REMPS_DEPLOY_CLI_CSV_TABLE_H_
#define REMPS_DEPLOY_CLI_CSV_TABLE_H_

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/base/status.h"

namespace remps {

struct CsvTable {
  std::filesystem::path path;
  std::vector<std::string> names;
  std::vector<std::vector<std::string>> rows;

  // The index of column `name`, if there is one.
  std::optional<size_t> Column(const std::string& name) const;
  // The number in row `row` of column `name`; nullopt for an empty cell or a
  // missing column. Fails on a cell that is not a number.
  Result<std::optional<double>> Number(size_t row,
                                       const std::string& name) const;
};

// The cells of one line (a trailing comma is an empty last cell).
std::vector<std::string> SplitCsvLine(const std::string& line);

// kNotFound for a missing or empty file; kInvalidArgument for a malformed row.
Result<CsvTable> ReadCsvTable(const std::filesystem::path& path);

}  // namespace remps

#endif  // REMPS_DEPLOY_CLI_CSV_TABLE_H_
