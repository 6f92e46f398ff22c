#include "common/model/chain_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace remps {
namespace {

std::vector<double> OneHot(int s) {
  return s == 0 ? std::vector<double>{1, 0} : std::vector<double>{0, 1};
}

TEST(ChainModelTest, ProbabilitiesMatchTheTableAndSumToOne) {
  for (const bool variant : {false, true}) {
    const ChainParams params{.k_only_in_s1 = variant};
    const ChainTransitionModel model(params);
    const std::vector<double> omega{0.35};
    for (int s = 0; s < 2; ++s) {
      for (int a = 0; a < 2; ++a) {
        double total = 0;
        for (int next = 0; next < 2; ++next) {
          const double p = std::exp(model.LogDensity(
              OneHot(s), std::vector<double>{double(a)}, OneHot(next), omega));
          EXPECT_NEAR(p, ChainTransitionProbability(params, s, a, next, 0.35),
                      1e-15);
          total += p;
        }
        EXPECT_NEAR(total, 1.0, 1e-15);
      }
    }
  }
}

TEST(ChainModelTest, GradientMatchesFiniteDifferences) {
  const ChainTransitionModel model(ChainParams{});
  const double h = 1e-6;
  for (int s = 0; s < 2; ++s) {
    for (int a = 0; a < 2; ++a) {
      for (int next = 0; next < 2; ++next) {
        const std::vector<double> action{double(a)};
        double grad = 0;
        model.LogDensityGradient(OneHot(s), action, OneHot(next),
                                 std::vector<double>{0.4}, {&grad, 1});
        const double fd = (model.LogDensity(OneHot(s), action, OneHot(next),
                                            std::vector<double>{0.4 + h}) -
                           model.LogDensity(OneHot(s), action, OneHot(next),
                                            std::vector<double>{0.4 - h})) /
                          (2 * h);
        EXPECT_NEAR(grad, fd, 1e-6) << s << a << next;
      }
    }
  }
}

TEST(ChainModelTest, ImpossibleTransitionHasMinusInfinityAndZeroGradient) {
  const ChainTransitionModel model(ChainParams{});
  double grad = 1;
  // ω = 0: a0 never fails, so s0 --a0--> s0 is impossible.
  const double log_p =
      model.LogDensityGradient(OneHot(0), std::vector<double>{0}, OneHot(0),
                               std::vector<double>{0.0}, {&grad, 1});
  EXPECT_EQ(log_p, -INFINITY);
  EXPECT_EQ(grad, 0.0);
}

}  // namespace
}  // namespace remps
