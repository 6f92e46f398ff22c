// The CSV files of a run directory (metrics.csv, status.csv, actors.csv) as a
// table of named columns. One rule for malformed input, shared by every
// command that reads them: a row without exactly the header's cells is
// refused, naming the file and the line; so is an iteration that comes twice
// (two runs in one directory, or a resume that did not trim the file).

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

// kNotFound for a missing or empty file; kInvalidArgument for a malformed row
// or an iteration that comes twice (CheckEachIterationOnce).
Result<CsvTable> ReadCsvTable(const std::filesystem::path& path);

// A table with an "iteration" column has each iteration once — once per
// actor where it has an "actor_id" column too; kInvalidArgument naming the
// line that repeats one and the line it repeats.
Status CheckEachIterationOnce(const CsvTable& table);

}  // namespace remps

#endif  // REMPS_DEPLOY_CLI_CSV_TABLE_H_
