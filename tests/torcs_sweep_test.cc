// `remps torcs-sweep` against the installed TORCS: a parameter swept, random
// setups reproduced from their seed, bad flags refused. Bounded by `timeout`.

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "tests/run_files.h"

namespace remps {
namespace {

std::string Sweep(const std::string& args) {
  return RempsCommand("torcs-sweep " + args + " 2>/dev/null");
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(TorcsSweepTest, SweepsAParameterOverItsValues) {
  const auto [out, status] = Capture(Sweep("--parameter 1 --values 0,1"));
  ASSERT_EQ(status, 0) << out;
  const auto lines = Lines(out);
  ASSERT_EQ(lines.size(), 3u) << out;
  EXPECT_EQ(lines[0].substr(0, 27), "kind,parameter,name,value,o");
  EXPECT_EQ(lines[1].substr(0, 23), "sweep,1,front_wing,0,0.");
  // Both laps completed, in different times (more wing, more drag).
  const auto time_of = [](const std::string& row) {
    std::vector<std::string> cells;
    std::stringstream s(row);
    for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
    EXPECT_EQ(cells[11], "1") << row;
    return std::stod(cells[12]);
  };
  EXPECT_LT(time_of(lines[1]), time_of(lines[2]));
}

TEST(TorcsSweepTest, RandomSetupsFollowFromTheirSeed) {
  const auto [first, status] = Capture(Sweep("--random 3 --seed 5 --jobs 2"));
  ASSERT_EQ(status, 0) << first;
  ASSERT_EQ(Lines(first).size(), 4u);
  // The same races in the same order: only the wall times may differ.
  const auto without_wall = [](const std::string& text) {
    std::string out;
    for (const std::string& line : Lines(text)) {
      out += line.substr(0, line.rfind(',', line.rfind(',') - 1)) + "\n";
    }
    return out;
  };
  const auto [second, again] = Capture(Sweep("--random 3 --seed 5 --jobs 1"));
  ASSERT_EQ(again, 0);
  EXPECT_EQ(without_wall(first), without_wall(second));
}

TEST(TorcsSweepTest, BadFlagsAreRefused) {
  EXPECT_EQ(Capture(Sweep("--omega 0.5,0.5")).second, 2);
  EXPECT_EQ(Capture(Sweep("--values 2")).second, 2);
  EXPECT_EQ(Capture(Sweep("--track nowhere")).second, 2);
}

}  // namespace
}  // namespace remps
