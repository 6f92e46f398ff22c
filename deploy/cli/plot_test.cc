#include "deploy/cli/plot.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "common/base/status_matchers.h"

namespace remps {
namespace {

class PlotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = std::filesystem::temp_directory_path() /
            ("remps_plot_test_" + std::to_string(::getpid()));
    std::filesystem::remove_all(root_);
    // Two seeds of one method: return 100 + 10·k ± 5, ω = 8 − k.
    for (int seed = 0; seed < 2; ++seed) {
      const auto run = root_ / ("remps-s" + std::to_string(seed));
      std::filesystem::create_directories(run);
      std::ofstream metrics(run / "metrics.csv");
      metrics << "iteration,return_mean,length_mean,omega_0\n";
      for (int k = 0; k < 3; ++k) {
        metrics << k << "," << 100 + 10 * k + (seed ? 5 : -5) << "," << 20 + k
                << "," << 8 - k << "\n";
      }
    }
  }
  void TearDown() override { std::filesystem::remove_all(root_); }

  std::string Read(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  std::filesystem::path root_;
};

TEST_F(PlotTest, DrawsEveryDefaultColumnWithTheMeanOverSeeds) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "gnuplot is not installed";
  const auto request = ParsePlotRequest(
      {"--out", (root_ / "figures").string(), "--group", "REMPS",
       (root_ / "remps-s0").string(), (root_ / "remps-s1").string()});
  ASSERT_TRUE(request.has_value()) << request.error().message();
  ASSERT_TRUE(Plot(*request));
  for (const char* column : {"return_mean", "length_mean", "omega_0"}) {
    const auto png = Read(root_ / "figures" / (std::string(column) + ".png"));
    ASSERT_GT(png.size(), 8u) << column;
    EXPECT_EQ(png.substr(1, 3), "PNG") << column;
    EXPECT_NE(
        Read(root_ / "figures" / (std::string(column) + ".svg")).find("<svg"),
        std::string::npos)
        << column;
  }
  // The mean over the two seeds: 100, 110, 120.
  const std::string data = Read(root_ / "figures" / "return_mean_REMPS.csv");
  EXPECT_NE(data.find("\n0,100,"), std::string::npos) << data;
  EXPECT_NE(data.find("\n2,120,"), std::string::npos) << data;
}

TEST_F(PlotTest, BadRequestsNameWhatIsWrong) {
  EXPECT_THAT(ParsePlotRequest({}), HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(ParsePlotRequest({"--group", "empty"}),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(ParsePlotRequest({"--bogus", "x"}),
              HasError(ErrorCode::kInvalidArgument));
  const auto missing = ParsePlotRequest({(root_ / "nothing").string()});
  ASSERT_TRUE(missing.has_value());
  const Status plotted = Plot(*missing);
  ASSERT_FALSE(plotted);
  EXPECT_NE(plotted.error().message().find("metrics.csv"), std::string::npos);
  const auto no_column =
      ParsePlotRequest({"--columns", "nope", "--out", (root_ / "f").string(),
                        (root_ / "remps-s0").string()});
  ASSERT_TRUE(no_column.has_value());
  const Status unknown = Plot(*no_column);
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().message().find("nope"), std::string::npos);
}

}  // namespace
}  // namespace remps
