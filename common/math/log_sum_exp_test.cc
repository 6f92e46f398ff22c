#include "common/math/log_sum_exp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace remps {
namespace {

TEST(LogSumExpTest, MatchesNaiveFormulaOnModerateInput) {
  const std::vector<double> x = {0.1, -1.5, 2.0};
  EXPECT_NEAR(LogSumExp(x),
              std::log(std::exp(0.1) + std::exp(-1.5) + std::exp(2.0)), 1e-14);
}

TEST(LogSumExpTest, StaysFiniteWhereNaiveFormulaOverflows) {
  const std::vector<double> x = {1000.0, 1000.0};
  EXPECT_NEAR(LogSumExp(x), 1000.0 + std::log(2.0), 1e-12);
  const std::vector<double> y = {-1000.0, -1001.0};
  EXPECT_NEAR(LogSumExp(y), -1000.0 + std::log1p(std::exp(-1.0)), 1e-12);
}

TEST(LogSumExpTest, EmptyIsMinusInfinity) {
  EXPECT_EQ(LogSumExp({}), -INFINITY);
}

TEST(SoftmaxTest, ProbabilitiesSumToOneAndKeepOrder) {
  const std::vector<double> x = {3.0, 1.0, 2.0};
  std::vector<double> p(3);
  Softmax(x, p);
  EXPECT_NEAR(p[0] + p[1] + p[2], 1.0, 1e-15);
  EXPECT_GT(p[0], p[2]);
  EXPECT_GT(p[2], p[1]);
}

}  // namespace
}  // namespace remps
