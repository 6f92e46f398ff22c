// Test helpers that read a run directory.

#ifndef REMPS_TESTS_RUN_FILES_H_
#define REMPS_TESTS_RUN_FILES_H_

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace remps {

// The whole of a file; empty if it does not exist (yet).
inline std::string Read(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// metrics.csv without its timing columns (names containing "_s"), which
// legitimately differ between runs; one line per row.
inline std::string MetricsWithoutTimes(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string out;
  std::vector<bool> keep;
  for (std::string line; std::getline(in, line);) {
    std::stringstream row(line);
    size_t c = 0;
    for (std::string cell; std::getline(row, cell, ','); ++c) {
      if (keep.size() <= c)
        keep.push_back(cell.find("_s") == std::string::npos);
      if (keep[c]) out += cell + ",";
    }
    out += "\n";
  }
  return out;
}

}  // namespace remps

#endif  // REMPS_TESTS_RUN_FILES_H_
