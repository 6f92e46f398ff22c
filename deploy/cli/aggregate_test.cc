#include "deploy/cli/aggregate.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/base/status_matchers.h"

namespace remps {
namespace {

class AggregateTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = std::filesystem::temp_directory_path() /
            ("remps_aggregate_test_" + std::to_string(::getpid()));
    std::filesystem::remove_all(root_);
  }
  void TearDown() override { std::filesystem::remove_all(root_); }

  std::filesystem::path Run(const std::string& name, const std::string& csv) {
    const auto dir = root_ / name;
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "metrics.csv") << csv;
    return dir;
  }

  std::filesystem::path root_;
};

TEST_F(AggregateTest, MeanAndStudentIntervalPerIteration) {
  const auto a = Run("a", "iteration,j_exact\n0,1\n1,2\n");
  const auto b = Run("b", "iteration,j_exact\n0,3\n1,\n");
  const auto rows = AggregateColumn({a, b}, "j_exact");
  ASSERT_TRUE(rows.has_value()) << rows.error().message();
  ASSERT_EQ(rows->size(), 2u);
  EXPECT_DOUBLE_EQ((*rows)[0].mean, 2.0);
  // sd = √2, n = 2: half-width t(1) · √2/√2 = 12.706.
  EXPECT_NEAR((*rows)[0].ci_high - 2.0, 12.706, 1e-9);
  EXPECT_EQ((*rows)[1].runs, 1u);  // the empty cell is skipped
  EXPECT_DOUBLE_EQ((*rows)[1].mean, 2.0);
}

TEST_F(AggregateTest, MissingColumnOrFileIsNamed) {
  const auto a = Run("a", "iteration,j_exact\n0,1\n");
  const auto missing = AggregateColumn({a}, "omega_0");
  ASSERT_FALSE(missing.has_value());
  EXPECT_NE(missing.error().message().find("no column 'omega_0'"),
            std::string::npos);
  EXPECT_THAT(AggregateColumn({root_ / "nope"}, "j_exact"),
              HasError(ErrorCode::kIo));
  const auto bad = Run("bad", "iteration,j_exact\nx,1\n");
  EXPECT_THAT(AggregateColumn({bad}, "j_exact"),
              HasError(ErrorCode::kInvalidArgument, "line 2: malformed row"));
  // A row short of the header's columns is refused as well, not skipped: the
  // plot and the table read rows the same way (both through AggregateColumn).
  const auto short_row = Run("short", "iteration,j_exact,kl\n0,1,2\n1,2\n");
  EXPECT_THAT(AggregateColumn({short_row}, "kl"),
              HasError(ErrorCode::kInvalidArgument, "line 3: malformed row"));
}

// Two runs in one file (or a resume that kept its stopped iteration) would be
// summed as one: refused, naming the repeated line and the first.
TEST_F(AggregateTest, AnIterationThatComesTwiceIsRefused) {
  const auto twice = Run("twice", "iteration,wall_s\n0,1\n1,2\n1,2\n2,3\n");
  EXPECT_THAT(AggregateColumn({twice}, "wall_s"),
              HasError(ErrorCode::kInvalidArgument,
                       "line 4: iteration 1 again (first on line 3)"));
  // Per actor, each iteration once for each actor.
  const auto dir = root_ / "actors";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "actors.csv")
      << "iteration,actor_id,transitions\n0,0,5\n0,1,6\n1,0,5\n1,1,6\n";
  EXPECT_TRUE(AggregateColumn({dir}, "actors.csv:transitions").has_value());
  std::ofstream(dir / "actors.csv", std::ios::app) << "1,0,5\n";
  EXPECT_THAT(AggregateColumn({dir}, "actors.csv:transitions"),
              HasError(ErrorCode::kInvalidArgument,
                       "line 6: iteration 1 of actor 0 again (first on line "
                       "4)"));
}

TEST(StudentT95Test, KnownQuantiles) {
  EXPECT_DOUBLE_EQ(StudentT95(9), 2.262);
  EXPECT_DOUBLE_EQ(StudentT95(1000), 1.96);
}

}  // namespace
}  // namespace remps
