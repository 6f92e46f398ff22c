#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "common/base/status_matchers.h"
#include "common/policy/chain_policy.h"
#include "common/policy/gaussian_policy.h"
#include "common/policy/linear_softmax_policy.h"

namespace remps {
namespace {

// ∇θ log π(a|s) against central differences of LogProb.
void ExpectGradientMatchesFiniteDifferences(Policy& policy,
                                            const std::vector<double>& state,
                                            const std::vector<double>& action) {
  std::vector<double> theta(policy.params().begin(), policy.params().end());
  std::vector<double> grad(policy.num_params());
  const double log_prob = policy.LogProbGradient(state, action, grad);
  EXPECT_NEAR(log_prob, policy.LogProb(state, action), 1e-12);
  const double h = 1e-6;
  for (int i = 0; i < policy.num_params(); ++i) {
    auto plus = theta, minus = theta;
    plus[i] += h;
    minus[i] -= h;
    ASSERT_TRUE(policy.SetParams(plus).has_value());
    const double up = policy.LogProb(state, action);
    ASSERT_TRUE(policy.SetParams(minus).has_value());
    const double down = policy.LogProb(state, action);
    EXPECT_NEAR(grad[i], (up - down) / (2 * h),
                1e-6 * std::max(1.0, std::abs(grad[i])))
        << policy.name() << " param " << i;
  }
  ASSERT_TRUE(policy.SetParams(theta).has_value());
}

TEST(ChainPolicyTest, ProbabilitiesGradientAndBounds) {
  auto policy = *ChainPolicy::Create(2, 0.3);
  const std::vector<double> s{1, 0};
  EXPECT_NEAR(std::exp(policy->LogProb(s, std::vector<double>{0})), 0.3, 1e-15);
  EXPECT_NEAR(std::exp(policy->LogProb(s, std::vector<double>{1})), 0.7, 1e-15);
  ExpectGradientMatchesFiniteDifferences(*policy, s, {0});
  ExpectGradientMatchesFiniteDifferences(*policy, s, {1});
  EXPECT_THAT(policy->SetParams(std::vector<double>{1.1}),
              HasError(ErrorCode::kOutOfRange));
  EXPECT_THAT(policy->SetParams(std::vector<double>{NAN}),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(ChainPolicy::Create(2, -0.1), HasError(ErrorCode::kOutOfRange));
  EXPECT_EQ(policy->params()[0], 0.3);
}

TEST(ChainPolicyTest, SampleFrequencyIsTheta) {
  auto policy = *ChainPolicy::Create(2, 0.2);
  Rng rng(1);
  std::vector<double> a(1);
  const int n = 200'000;
  int forward = 0;
  for (int i = 0; i < n; ++i) {
    const double lp = policy->Sample(std::vector<double>{0, 1}, rng, a);
    EXPECT_EQ(lp, policy->LogProb(std::vector<double>{0, 1}, a));
    forward += a[0] == 0;
  }
  EXPECT_NEAR(forward / double(n), 0.2, 5 * std::sqrt(0.16 / n));
}

TEST(LinearSoftmaxPolicyTest, GradientMatchesFiniteDifferences) {
  auto policy = *LinearSoftmaxPolicy::Create(4, 3);
  Rng rng(2);
  std::vector<double> theta(policy->num_params());
  for (double& t : theta) t = rng.Normal();
  ASSERT_TRUE(policy->SetParams(theta).has_value());
  const std::vector<double> s{0.1, -0.5, 0.3, 1.2};
  for (int a = 0; a < 3; ++a)
    ExpectGradientMatchesFiniteDifferences(*policy, s, {double(a)});
}

TEST(LinearSoftmaxPolicyTest,
     ZeroParametersAreUniformAndSamplesFollowProbabilities) {
  auto policy = *LinearSoftmaxPolicy::Create(2, 3);
  const std::vector<double> s{0.4, -0.2};
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(policy->LogProb(s, std::vector<double>{double(a)}),
                -std::log(3.0), 1e-15);
  }
  ASSERT_TRUE(
      policy->SetParams(std::vector<double>{1, 0, 0.5, 0, 0, 0, -1, 2, 0})
          .has_value());
  std::vector<double> p(3);
  policy->Probabilities(s, p);
  Rng rng(3);
  std::vector<int> counts(3, 0);
  std::vector<double> a(1);
  const int n = 300'000;
  for (int i = 0; i < n; ++i) {
    policy->Sample(s, rng, a);
    ++counts[static_cast<int>(a[0])];
  }
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(counts[k] / double(n), p[k],
                5 * std::sqrt(p[k] * (1 - p[k]) / n));
  }
}

TEST(LinearSoftmaxPolicyTest, RejectsBadShapesAndParameters) {
  EXPECT_THAT(LinearSoftmaxPolicy::Create(0, 2),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(LinearSoftmaxPolicy::Create(4, 1),
              HasError(ErrorCode::kInvalidArgument));
  auto policy = *LinearSoftmaxPolicy::Create(4, 2);
  const auto wrong_size = policy->SetParams(std::vector<double>(9, 0.0));
  ASSERT_FALSE(wrong_size.has_value());
  EXPECT_NE(wrong_size.error().message().find("10 parameters"),
            std::string::npos);
  std::vector<double> with_inf(10, 0.0);
  with_inf[3] = INFINITY;
  EXPECT_THAT(policy->SetParams(with_inf),
              HasError(ErrorCode::kInvalidArgument));
}

std::unique_ptr<GaussianPolicy> RandomGaussian(std::vector<int> hidden) {
  auto policy = *GaussianPolicy::Create(3, 2,
                                        {.hidden_widths = hidden,
                                         .initial_log_std = -0.5,
                                         .initial_weight_scale = 1.0,
                                         .init_seed = 4});
  std::vector<double> theta(policy->params().begin(), policy->params().end());
  Rng rng(5);
  for (double& t : theta) t += 0.1 * rng.Normal();
  EXPECT_TRUE(policy->SetParams(theta).has_value());
  return policy;
}

TEST(GaussianPolicyTest, LinearAndMlpGradientsMatchFiniteDifferences) {
  const std::vector<double> s{0.2, -1.0, 0.7};
  const std::vector<double> a{0.3, -0.4};
  for (const auto& hidden : {std::vector<int>{}, std::vector<int>{8, 6}}) {
    auto policy = RandomGaussian(hidden);
    ExpectGradientMatchesFiniteDifferences(*policy, s, a);
  }
}

TEST(GaussianPolicyTest, SamplesHaveTheMeanAndStdOfThePolicy) {
  auto policy =
      *GaussianPolicy::Create(3, 1, {.initial_log_std = std::log(0.5)});
  // Linear mean with weights (1, 2, 0) and bias 0.5.
  ASSERT_TRUE(
      policy->SetParams(std::vector<double>{1, 2, 0, 0.5, std::log(0.5)})
          .has_value());
  const std::vector<double> s{0.1, 0.2, 9.0};
  Rng rng(6);
  std::vector<double> a(1);
  const int n = 200'000;
  double sum = 0, sum_sq = 0;
  for (int i = 0; i < n; ++i) {
    const double lp = policy->Sample(s, rng, a);
    ASSERT_NEAR(lp, policy->LogProb(s, a), 1e-10);
    sum += a[0];
    sum_sq += a[0] * a[0];
  }
  const double mean = sum / n, std = std::sqrt(sum_sq / n - mean * mean);
  EXPECT_NEAR(mean, 0.1 + 0.4 + 0.5, 5 * 0.5 / std::sqrt(n));
  EXPECT_NEAR(std, 0.5, 5 * 0.5 / std::sqrt(2.0 * n));
}

TEST(GaussianPolicyTest, CloneIsIndependent) {
  auto policy = RandomGaussian({4});
  auto clone = policy->Clone();
  std::vector<double> theta(policy->num_params(), 0.0);
  ASSERT_TRUE(clone->SetParams(theta).has_value());
  EXPECT_NE(policy->params()[0], 0.0);
}

TEST(GaussianPolicyTest, RejectsOutOfRangeLogStd) {
  auto policy = RandomGaussian({});
  std::vector<double> theta(policy->params().begin(), policy->params().end());
  theta.back() = 50;
  EXPECT_THAT(policy->SetParams(theta), HasError(ErrorCode::kOutOfRange));
  EXPECT_THAT(GaussianPolicy::Create(3, 1, {.initial_log_std = -100}),
              HasError(ErrorCode::kOutOfRange));
}

// ---- Batched methods: each override against Policy's per-sample default.

// A block of n random states (and actions), stored as columns with a stride
// larger than n, as the projections pass them.
struct Block {
  std::vector<double> states, actions;
  size_t n, stride;
  int state_dim, action_dim;
  SampleColumns State() const { return {states.data(), n, stride, state_dim}; }
  SampleColumns Action() const {
    return {actions.data(), n, stride, action_dim};
  }
};

Block RandomBlock(size_t n, int state_dim, int action_dim, int num_actions) {
  Rng rng(4);
  Block b{std::vector<double>((n + 3) * state_dim),
          std::vector<double>((n + 3) * action_dim),
          n,
          n + 3,
          state_dim,
          action_dim};
  for (double& s : b.states) s = rng.Normal();
  for (double& a : b.actions)
    a = num_actions > 0 ? std::floor(rng.Uniform() * num_actions)
                        : rng.Normal();
  return b;
}

void ExpectNear(const std::vector<double>& batched,
                const std::vector<double>& reference, const char* what) {
  ASSERT_EQ(batched.size(), reference.size()) << what;
  for (size_t k = 0; k < reference.size(); ++k) {
    EXPECT_NEAR(batched[k], reference[k],
                1e-12 * std::max(1.0, std::abs(reference[k])))
        << what << " " << k;
  }
}

TEST(LinearSoftmaxPolicyTest, BlockMethodsEqualThePerSampleOnes) {
  for (int num_actions : {2, 3}) {
    auto policy = *LinearSoftmaxPolicy::Create(4, num_actions);
    Rng rng(2);
    std::vector<double> theta(policy->num_params());
    for (double& t : theta) t = rng.Normal();
    ASSERT_TRUE(policy->SetParams(theta).has_value());
    const size_t n = 37;
    const Block b = RandomBlock(n, 4, 1, num_actions);
    std::vector<double> coefficients(n * num_actions), row_coefficients(n);
    for (double& c : coefficients) c = rng.Normal();
    for (double& c : row_coefficients) c = rng.Normal();
    row_coefficients[5] = 0;

    std::vector<double> log_probs(n * num_actions), reference(n * num_actions);
    policy->AllActionLogProbsBlock(b.State(), log_probs);
    policy->Policy::AllActionLogProbsBlock(b.State(), reference);
    ExpectNear(log_probs, reference, "log pi");

    std::vector<double> grad(policy->num_params(), 0.5), grad_reference = grad;
    policy->AccumulateScoreBlock(b.State(), log_probs, coefficients, grad);
    policy->Policy::AccumulateScoreBlock(b.State(), reference, coefficients,
                                         grad_reference);
    ExpectNear(grad, grad_reference, "mixture score");

    std::vector<double> rows(n * policy->num_params()),
        rows_reference(rows.size());
    policy->ScoreRowsBlock(b.State(), log_probs, coefficients, rows);
    policy->Policy::ScoreRowsBlock(b.State(), reference, coefficients,
                                   rows_reference);
    ExpectNear(rows, rows_reference, "score rows");

    std::vector<double> chosen(n), chosen_reference(n);
    grad.assign(policy->num_params(), 0.0);
    grad_reference = grad;
    policy->LogProbGradientBlock(b.State(), b.Action(), row_coefficients,
                                 chosen, grad);
    policy->Policy::LogProbGradientBlock(b.State(), b.Action(),
                                         row_coefficients, chosen_reference,
                                         grad_reference);
    ExpectNear(chosen, chosen_reference, "log pi of the taken action");
    ExpectNear(grad, grad_reference, "score of the taken action");
  }
}

TEST(GaussianPolicyTest, BlockGradientEqualsThePerSampleOne) {
  auto policy = *GaussianPolicy::Create(5, 2,
                                        {.hidden_widths = {8},
                                         .initial_log_std = -0.3,
                                         .initial_weight_scale = 1.0,
                                         .init_seed = 3});
  const size_t n = 29;
  const Block b = RandomBlock(n, 5, 2, 0);
  Rng rng(6);
  std::vector<double> coefficients(n);
  for (double& c : coefficients) c = rng.Normal();
  coefficients[3] = 0;
  std::vector<double> log_probs(n), reference(n),
      grad(policy->num_params(), 0.25), grad_reference = grad;
  policy->LogProbGradientBlock(b.State(), b.Action(), coefficients, log_probs,
                               grad);
  policy->Policy::LogProbGradientBlock(b.State(), b.Action(), coefficients,
                                       reference, grad_reference);
  ExpectNear(log_probs, reference, "log pi");
  ExpectNear(grad, grad_reference, "score");
}

}  // namespace
}  // namespace remps
