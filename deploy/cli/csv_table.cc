#include "deploy/cli/csv_table.h"

#include <fstream>
#include <map>
#include <sstream>
#include <utility>

#include "common/base/number_list.h"

namespace remps {

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

std::optional<size_t> CsvTable::Column(const std::string& name) const {
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return i;
  }
  return std::nullopt;
}

Result<std::optional<double>> CsvTable::Number(size_t row,
                                               const std::string& name) const {
  const auto column = Column(name);
  if (!column || rows[row][*column].empty()) return std::nullopt;
  const auto value = ParseNumber(rows[row][*column]);
  if (!value) {
    return InvalidArgumentError("'" + path.string() + "': '" +
                                rows[row][*column] + "' in column " + name +
                                " is not a number");
  }
  return *value;
}

Result<CsvTable> ReadCsvTable(const std::filesystem::path& path) {
  std::ifstream in(path);
  CsvTable table{.path = path};
  std::string line;
  if (!in || !std::getline(in, line)) {
    return NotFoundError("'" + path.string() + "' does not exist or is empty");
  }
  table.names = SplitCsvLine(line);
  for (size_t number = 2; std::getline(in, line); ++number) {
    std::vector<std::string> cells = SplitCsvLine(line);
    if (cells.size() != table.names.size()) {
      return InvalidArgumentError("'" + path.string() + "' line " +
                                  std::to_string(number) + ": malformed row '" +
                                  line + "'");
    }
    table.rows.push_back(std::move(cells));
  }
  REMPS_RETURN_IF_ERROR(CheckEachIterationOnce(table));
  return table;
}

Status CheckEachIterationOnce(const CsvTable& table) {
  const std::optional<size_t> iteration = table.Column("iteration");
  if (!iteration) return OkStatus();
  const std::optional<size_t> actor = table.Column("actor_id");
  // Line of each (iteration, actor) key; rows start on line 2.
  std::map<std::pair<std::string, std::string>, size_t> first_line;
  for (size_t row = 0; row < table.rows.size(); ++row) {
    const auto& cells = table.rows[row];
    const std::pair<std::string, std::string> key{
        cells[*iteration], actor ? cells[*actor] : std::string()};
    const auto [seen, fresh] = first_line.emplace(key, row + 2);
    if (fresh) continue;
    return InvalidArgumentError(
        "'" + table.path.string() + "' line " + std::to_string(row + 2) +
        ": iteration " + key.first +
        (actor ? " of actor " + key.second : std::string()) +
        " again (first on line " + std::to_string(seen->second) +
        "): the file holds two runs, or a resume that did not trim it");
  }
  return OkStatus();
}

}  // namespace remps
