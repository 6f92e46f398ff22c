#include "common/math/adam.h"

#include "common/base/status_matchers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace remps {
namespace {

TEST(AdamTest, FirstStepMovesEachCoordinateByTheLearningRate) {
  Adam adam(2, {.learning_rate = 0.1});
  std::vector<double> x = {1.0, 1.0};
  adam.AscentStep(std::vector<double>{3.0, -0.001}, x);
  // Bias-corrected m̂/√v̂ = sign(g) on the first step.
  EXPECT_NEAR(x[0], 1.1, 1e-6);
  EXPECT_NEAR(x[1], 0.9, 1e-4);
  EXPECT_EQ(adam.steps(), 1u);
}

TEST(AdamTest, MaximisesAConcaveQuadratic) {
  Adam adam(2, {.learning_rate = 0.05});
  std::vector<double> x = {0.0, 0.0};
  for (int i = 0; i < 2000; ++i) {
    // f = −(x0 − 2)² − 3(x1 + 1)².
    adam.AscentStep(std::vector<double>{-2 * (x[0] - 2), -6 * (x[1] + 1)}, x);
  }
  EXPECT_NEAR(x[0], 2.0, 1e-3);
  EXPECT_NEAR(x[1], -1.0, 1e-3);
}

TEST(AdamTest, RestoredStateContinuesIdentically) {
  Adam a(1, {}), b(1, {});
  std::vector<double> xa = {0.0}, xb;
  for (int i = 0; i < 5; ++i) a.AscentStep(std::vector<double>{1.0 + i}, xa);
  ASSERT_TRUE(
      b.Restore(a.first_moment(), a.second_moment(), a.steps()).has_value());
  xb = xa;
  a.AscentStep(std::vector<double>{0.5}, xa);
  b.AscentStep(std::vector<double>{0.5}, xb);
  EXPECT_EQ(xa[0], xb[0]);
  EXPECT_THAT(b.Restore({1.0, 2.0}, {1.0, 2.0}, 3),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(b.Restore({NAN}, {1.0}, 3),
              HasError(ErrorCode::kInvalidArgument));
}

}  // namespace
}  // namespace remps

namespace remps {
namespace {

TEST(AdamDeathTest, AGradientOfTheWrongSizeDies) {
  Adam adam(3, {});
  std::vector<double> x(3, 0.0), gradient(2, 1.0);
  EXPECT_DEATH(adam.AscentStep(gradient, x), "gradient.size\\(\\) == m_.size\\(\\)");
}

}  // namespace
}  // namespace remps
