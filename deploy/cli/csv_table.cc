#include "deploy/cli/csv_table.h"

#include <fstream>
#include <sstream>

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
  return table;
}

}  // namespace remps
