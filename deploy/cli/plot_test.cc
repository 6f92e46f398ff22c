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
  EXPECT_NE(data.find("\n0,0,100,"), std::string::npos) << data;
  EXPECT_NE(data.find("\n2,2,120,"), std::string::npos) << data;
  // Axes in words, a band where there are several runs, and how many.
  const std::string script = Read(root_ / "figures" / "plot.gp");
  EXPECT_NE(script.find("set ylabel \"mean return per episode\""),
            std::string::npos)
      << script;
  EXPECT_NE(script.find("set xlabel \"iteration\""), std::string::npos);
  EXPECT_NE(script.find("filledcurves"), std::string::npos);
  EXPECT_NE(script.find("REMPS (mean of 2 runs, 95% band)"), std::string::npos)
      << script;
}

TEST_F(PlotTest, SamplesOnTheXAxisRuntimeColumnsAndTheRunsOwnDirectory) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "gnuplot is not installed";
  const auto run = root_ / "one";
  std::filesystem::create_directories(run);
  // Iterations of 100 then 300 transitions; two actors.
  std::ofstream(run / "metrics.csv")
      << "iteration,samples,return_mean,wall_s\n0,100,5,0.5\n1,300,7,0.5\n";
  std::ofstream(run / "status.csv")
      << "iteration,ingest_per_second\n0,1000\n1,3000\n";
  std::ofstream(run / "actors.csv")
      << "iteration,actor_id,transitions_per_second,idle_share\n"
         "0,0,10,0.5\n0,1,30,0.7\n1,0,20,0.6\n1,1,40,0.8\n";
  const auto request = ParsePlotRequest(
      {"--x", "samples", "--columns",
       "return_mean,status.csv:ingest_per_second,actors.csv:transitions_per_"
       "second,actors.csv:idle_share",
       run.string()});
  ASSERT_TRUE(request.has_value()) << request.error().message();
  // No --out: under the run's own directory, not the current one.
  EXPECT_EQ(request->out, run / "figures");
  ASSERT_TRUE(Plot(*request));
  const auto figures = run / "figures";
  // x: transitions sampled so far (100, then 400).
  EXPECT_NE(Read(figures / "return_mean_one.csv").find("\n1,400,7,"),
            std::string::npos)
      << Read(figures / "return_mean_one.csv");
  EXPECT_NE(Read(figures / "status_csv_ingest_per_second_one.csv")
                .find("\n1,400,3000,"),
            std::string::npos);
  // Rates of the actors add up; shares are averaged.
  EXPECT_NE(Read(figures / "actors_csv_transitions_per_second_one.csv")
                .find("\n1,400,60,"),
            std::string::npos);
  EXPECT_NE(
      Read(figures / "actors_csv_idle_share_one.csv").find("\n1,400,0.7,"),
      std::string::npos);
  const std::string script = Read(figures / "plot.gp");
  EXPECT_NE(script.find("set xlabel \"transitions sampled\""),
            std::string::npos);
  EXPECT_NE(script.find("learner ingest while collecting (transitions/s)"),
            std::string::npos);
  // One run: no band, and the legend says so.
  EXPECT_EQ(script.find("filledcurves"), std::string::npos);
  EXPECT_NE(script.find("one (1 run)"), std::string::npos);
  EXPECT_EQ(Read(figures / "status_csv_ingest_per_second.png").substr(1, 3),
            "PNG");
  EXPECT_THAT(ParsePlotRequest({"--columns", "bogus.csv:x", run.string()}),
              HasError(ErrorCode::kInvalidArgument, "FILE:COLUMN"));
  EXPECT_THAT(ParsePlotRequest({"--x", "time", run.string()}),
              HasError(ErrorCode::kInvalidArgument));
}

// ω by the environment's names, one page of every figure, and per-actor
// lines.
TEST_F(PlotTest, NamedOmegaAPanelAndALinePerActor) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "gnuplot is not installed";
  const auto run = root_ / "named";
  std::filesystem::create_directories(run);
  std::ofstream(run / "metrics.csv")
      << "iteration,return_mean,length_mean,omega_0\n0,5,10,1\n1,7,11,2\n";
  std::ofstream(run / "configuration.csv")
      << "column,name,unit,low,high,default\nomega_0,friction,N s/m,0.1,5,2\n";
  std::ofstream(run / "status.csv")
      << "iteration,ingest_per_second\n0,1000\n1,3000\n";
  std::ofstream(run / "actors.csv")
      << "iteration,actor_id,transitions_per_second\n"
         "0,0,10\n0,1,30\n1,0,20\n1,1,40\n";
  auto request = ParsePlotRequest({run.string()});
  ASSERT_TRUE(request.has_value()) << request.error().message();
  ASSERT_TRUE(Plot(*request));
  const auto figures = run / "figures";
  std::string script = Read(figures / "plot.gp");
  EXPECT_NE(
      script.find("set ylabel \"configuration: friction [N s/m] (omega_0)\""),
      std::string::npos)
      << script;
  // A distributed run's defaults include its throughput; four figures, one
  // page of two rows.
  EXPECT_EQ(Read(figures / "status_csv_ingest_per_second.png").substr(1, 3),
            "PNG");
  EXPECT_NE(script.find("set multiplot layout 2,2"), std::string::npos);
  EXPECT_EQ(Read(figures / "panel.png").substr(1, 3), "PNG");
  EXPECT_NE(Read(figures / "panel.svg").find("<svg"), std::string::npos);

  request = ParsePlotRequest({"--per-actor", "--columns",
                              "actors.csv:transitions_per_second", "--out",
                              (root_ / "per-actor").string(), run.string()});
  ASSERT_TRUE(request.has_value()) << request.error().message();
  ASSERT_TRUE(Plot(*request));
  const auto per_actor = root_ / "per-actor";
  EXPECT_NE(
      Read(per_actor / "actors_csv_transitions_per_second_named_actor0.csv")
          .find("\n1,1,20,"),
      std::string::npos);
  EXPECT_NE(
      Read(per_actor / "actors_csv_transitions_per_second_named_actor1.csv")
          .find("\n1,1,40,"),
      std::string::npos);
  script = Read(per_actor / "plot.gp");
  EXPECT_NE(script.find("\"actor 1 (1 run)\""), std::string::npos) << script;

  EXPECT_THAT(ParsePlotRequest({"--columns", "return_mean@1", run.string()}),
              HasError(ErrorCode::kInvalidArgument, "actors.csv:NAME@K"));
  request = ParsePlotRequest({"--per-actor", root_.string() + "/remps-s0"});
  ASSERT_TRUE(request.has_value());
  EXPECT_THAT(Plot(*request), HasError(ErrorCode::kNotFound, "names no actor"));
}

// Flags may follow the runs of a group.
TEST_F(PlotTest, FlagsAfterAGroupsRunsAreFlags) {
  const auto request =
      ParsePlotRequest({"--group", "A", "runs/a1", "runs/a2", "--out", "figs",
                        "--group", "B", "runs/b1", "--x", "samples"});
  ASSERT_TRUE(request.has_value()) << request.error().message();
  ASSERT_EQ(request->groups.size(), 2u);
  EXPECT_EQ(request->groups[0].name, "A");
  EXPECT_EQ(request->groups[0].runs,
            (std::vector<std::filesystem::path>{"runs/a1", "runs/a2"}));
  EXPECT_EQ(request->groups[1].runs,
            (std::vector<std::filesystem::path>{"runs/b1"}));
  EXPECT_EQ(request->out, std::filesystem::path("figs"));
  EXPECT_EQ(request->x, XAxis::kSamples);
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
