#include "common/math/bounded_minimizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace remps {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Rosenbrock: minimum 0 at (1, 1).
double Rosenbrock(std::span<const double> x, std::span<double> g) {
  const double a = 1 - x[0], b = x[1] - x[0] * x[0];
  if (!g.empty()) {
    g[0] = -2 * a - 400 * x[0] * b;
    g[1] = 200 * b;
  }
  return a * a + 100 * b * b;
}

TEST(BoundedMinimizerTest, FindsTheUnconstrainedMinimum) {
  const auto result =
      MinimizeBounded(Rosenbrock, {-1.2, 1.0}, {-kInf, -kInf}, {kInf, kInf});
  ASSERT_TRUE(result.has_value()) << result.error().message();
  EXPECT_NEAR(result->x[0], 1.0, 1e-5);
  EXPECT_NEAR(result->x[1], 1.0, 1e-5);
  EXPECT_GT(result->evaluations, 0);
}

TEST(BoundedMinimizerTest, RespectsBounds) {
  const auto result =
      MinimizeBounded(Rosenbrock, {0.0, 0.0}, {-2, -2}, {0.5, 2});
  ASSERT_TRUE(result.has_value());
  EXPECT_LE(result->x[0], 0.5);
  EXPECT_NEAR(result->x[0], 0.5,
              1e-6);  // the constrained minimum lies on the bound
}

TEST(BoundedMinimizerTest, NonFiniteObjectiveIsAnError) {
  // f(x) = x for x >= 0 and NaN below: the descent direction leads out of the
  // domain.
  const Objective half_line = [](std::span<const double> x,
                                 std::span<double> g) {
    if (!g.empty()) g[0] = 1;
    return x[0] >= 0 ? x[0] : NAN;
  };
  const auto result = MinimizeBounded(half_line, {1.0}, {-kInf}, {kInf});
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().code(), ErrorCode::kNumerical);
}

TEST(BoundedMinimizerTest, RejectsAStartOutsideTheBox) {
  const auto outside = MinimizeBounded(Rosenbrock, {3.0, 0.0}, {-2, -2}, {2, 2});
  ASSERT_FALSE(outside.has_value());
  EXPECT_EQ(outside.error().code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(outside.error().message().find("x0[0]"), std::string::npos);
  const auto short_start = MinimizeBounded(Rosenbrock, {0.0}, {-2, -2}, {2, 2});
  ASSERT_FALSE(short_start.has_value());
  EXPECT_EQ(short_start.error().code(), ErrorCode::kInvalidArgument);
}

TEST(BoundedMinimizerTest, SaysWhyItStopped) {
  const auto converged =
      MinimizeBounded(Rosenbrock, {-1.2, 1.0}, {-kInf, -kInf}, {kInf, kInf});
  ASSERT_TRUE(converged.has_value());
  EXPECT_TRUE(converged->stop == StopReason::kConverged ||
              converged->stop == StopReason::kRoundOff)
      << converged->description;
  const auto at_minimum =
      MinimizeBounded(Rosenbrock, {1.0, 1.0}, {-kInf, -kInf}, {kInf, kInf});
  ASSERT_TRUE(at_minimum.has_value());
  EXPECT_EQ(at_minimum->stop, StopReason::kStartStationary);
  MinimizerOptions few;
  few.max_evaluations = 3;
  const auto limited =
      MinimizeBounded(Rosenbrock, {-1.2, 1.0}, {-kInf, -kInf}, {kInf, kInf}, few);
  ASSERT_TRUE(limited.has_value());
  EXPECT_EQ(limited->stop, StopReason::kEvaluationLimit) << limited->description;
}

}  // namespace
}  // namespace remps
