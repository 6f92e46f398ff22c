#include "learner/remps/adaptive_epsilon.h"

#include <gtest/gtest.h>

namespace remps {
namespace {

constexpr AdaptiveEpsilonOptions kOptions{.min = 1e-3,
                                          .max = 4e-2,
                                          .shrink = 0.5,
                                          .grow = 2,
                                          .low_ratio = 0.25,
                                          .high_ratio = 0.75};

// One step that promised `predicted` over a mean reward of 1 and delivered
// `realised`; the bound the next step gets.
double AfterOneStep(AdaptiveEpsilon& bound, double predicted, double realised) {
  bound.Before(1.0);
  bound.After(1.0 + predicted, 1.0);
  return bound.Before(1.0 + realised);
}

TEST(AdaptiveEpsilonTest, TheFirstStepUsesTheConfiguredBound) {
  AdaptiveEpsilon bound(kOptions, 1e-2);
  EXPECT_DOUBLE_EQ(bound.Before(3.0), 1e-2);
}

TEST(AdaptiveEpsilonTest, ShrinksGrowsOrKeepsByWhatTheStepDelivered) {
  AdaptiveEpsilon worse(kOptions, 1e-2), little(kOptions, 1e-2),
      most(kOptions, 1e-2), middle(kOptions, 1e-2);
  EXPECT_DOUBLE_EQ(AfterOneStep(worse, 0.2, -0.1), 5e-3);   // ρ = -0.5
  EXPECT_DOUBLE_EQ(AfterOneStep(little, 0.2, 0.04), 5e-3);  // ρ = 0.2
  EXPECT_DOUBLE_EQ(AfterOneStep(most, 0.2, 0.18), 2e-2);    // ρ = 0.9
  EXPECT_DOUBLE_EQ(AfterOneStep(middle, 0.2, 0.1), 1e-2);   // ρ = 0.5
}

TEST(AdaptiveEpsilonTest, StaysWithinItsBoundsAndIgnoresEmptyPromises) {
  AdaptiveEpsilon high(kOptions, 1.0);  // clamped into [min, max]
  EXPECT_DOUBLE_EQ(high.epsilon(), 4e-2);
  EXPECT_DOUBLE_EQ(AfterOneStep(high, 0.2, 0.2), 4e-2);
  AdaptiveEpsilon low(kOptions, 1.5e-3);
  EXPECT_DOUBLE_EQ(AfterOneStep(low, 0.2, -1), 1e-3);
  AdaptiveEpsilon nothing(kOptions, 1e-2);
  EXPECT_DOUBLE_EQ(AfterOneStep(nothing, 0.0, -1), 1e-2);  // predicted 0
  EXPECT_DOUBLE_EQ(AfterOneStep(nothing, -0.1, 1), 1e-2);  // predicted < 0
}

TEST(AdaptiveEpsilonTest, ARestoredBoundDecidesAsTheOriginal) {
  AdaptiveEpsilon original(kOptions, 1e-2);
  original.Before(1.0);
  original.After(1.3, 1.0);
  AdaptiveEpsilon restored(kOptions, 2e-2);
  ASSERT_TRUE(restored.Restore(original.state()).has_value());
  EXPECT_DOUBLE_EQ(restored.Before(1.01), original.Before(1.01));
  EXPECT_DOUBLE_EQ(restored.epsilon(), 5e-3);
  // A state outside the config's bounds is refused, naming them.
  const Status refused = restored.Restore({.epsilon = 0.5});
  ASSERT_FALSE(refused.has_value());
  EXPECT_NE(refused.error().message().find("outside the config's"),
            std::string::npos);
}

TEST(AdaptiveEpsilonTest, BadOptionsNameTheirField) {
  AdaptiveEpsilonOptions bad = kOptions;
  bad.max = 1e-4;  // below min
  ASSERT_FALSE(ValidateAdaptiveEpsilon(bad).has_value());
  EXPECT_NE(ValidateAdaptiveEpsilon(bad).error().message().find(
                "adaptive_epsilon.max must be >= min"),
            std::string::npos);
  bad = kOptions;
  bad.shrink = 1;
  EXPECT_NE(ValidateAdaptiveEpsilon(bad).error().message().find("shrink"),
            std::string::npos);
  bad = kOptions;
  bad.high_ratio = 0.1;
  EXPECT_NE(ValidateAdaptiveEpsilon(bad).error().message().find("high_ratio"),
            std::string::npos);
  EXPECT_TRUE(ValidateAdaptiveEpsilon(kOptions).has_value());
}

}  // namespace
}  // namespace remps
