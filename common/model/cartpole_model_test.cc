#include "common/model/cartpole_model.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <vector>

namespace remps {
namespace {

const CartPoleState kState = {0.1, -0.3, 0.05, 0.2};

// The covariance σ_a² v vᵀ + σ_s² I and mean of the next state, built
// independently of the model's Sherman–Morrison code.
struct Gaussian {
  Eigen::Vector4d mean;
  Eigen::Matrix4d covariance;
};

Gaussian NextStateGaussian(const CartPoleParams& params, int action,
                           double omega) {
  const CartPoleForceResponse r = CartPoleStepResponse(kState);
  const Eigen::Vector4d v(r.sensitivity.data());
  const CartPoleState mean =
      CartPoleDeterministicStep(kState, CartPoleForceSign(action) * omega);
  return {
      Eigen::Vector4d(mean.data()),
      params.action_noise_std * params.action_noise_std * v * v.transpose() +
          params.state_noise_std * params.state_noise_std *
              Eigen::Matrix4d::Identity()};
}

double DenseLogDensity(const Gaussian& g, const Eigen::Vector4d& x) {
  const Eigen::LLT<Eigen::Matrix4d> llt(g.covariance);
  const Eigen::Vector4d z = llt.matrixL().solve(x - g.mean);
  const double log_det =
      2 * llt.matrixL().toDenseMatrix().diagonal().array().log().sum();
  return -0.5 *
         (z.squaredNorm() + log_det + 4 * std::log(2 * std::numbers::pi));
}

std::vector<double> StateVector() { return {kState.begin(), kState.end()}; }

TEST(CartPoleModelTest, LogDensityEqualsTheDenseGaussianFormula) {
  const CartPoleParams params;
  const auto model = *CartPoleTransitionModel::Create(params);
  const Gaussian g = NextStateGaussian(params, 1, 8.0);
  Rng rng(3);
  for (int k = 0; k < 20; ++k) {
    Eigen::Vector4d x = g.mean;
    for (int i = 0; i < 4; ++i) x(i) += 3e-3 * rng.Normal();
    x += 0.05 * rng.Normal() *
         Eigen::Vector4d(CartPoleStepResponse(kState).sensitivity.data());
    const std::vector<double> next(x.data(), x.data() + 4);
    EXPECT_NEAR(model.LogDensity(StateVector(), std::vector<double>{1}, next,
                                 std::vector<double>{8.0}),
                DenseLogDensity(g, x), 1e-8);
  }
}

TEST(CartPoleModelTest, DensityIntegratesToOne) {
  // Importance sampling from a wider Gaussian q = N(μ, 2Σ): E_q[p/q] = ∫ p = 1.
  const CartPoleParams params;
  const auto model = *CartPoleTransitionModel::Create(params);
  const Gaussian g = NextStateGaussian(params, 0, 5.0);
  const Gaussian q{g.mean, 2.0 * g.covariance};
  const Eigen::Matrix4d l = Eigen::LLT<Eigen::Matrix4d>(q.covariance).matrixL();
  Rng rng(8);
  const int n = 200'000;
  double sum = 0, sum_sq = 0;
  for (int k = 0; k < n; ++k) {
    Eigen::Vector4d z;
    for (int i = 0; i < 4; ++i) z(i) = rng.Normal();
    const Eigen::Vector4d x = q.mean + l * z;
    const std::vector<double> next(x.data(), x.data() + 4);
    const double ratio =
        std::exp(model.LogDensity(StateVector(), std::vector<double>{0}, next,
                                  std::vector<double>{5.0}) -
                 DenseLogDensity(q, x));
    sum += ratio;
    sum_sq += ratio * ratio;
  }
  const double mean = sum / n;
  const double se = std::sqrt((sum_sq / n - mean * mean) / n);
  EXPECT_NEAR(mean, 1.0, 5 * se);
  EXPECT_LT(se, 0.01);
}

TEST(CartPoleModelTest, MatchesTheEmpiricalDistributionOfSampledNextStates) {
  const CartPoleParams params;
  auto env = *CartPoleCmdp::Create(params);
  ASSERT_TRUE(env->Configure(std::vector<double>{12.0}).has_value());
  const Gaussian g = NextStateGaussian(params, 1, 12.0);
  const Eigen::Matrix4d l = Eigen::LLT<Eigen::Matrix4d>(g.covariance).matrixL();
  Rng rng(12);
  std::vector<double> obs(4);
  const int n = 100'000;
  Eigen::Vector4d mean_z = Eigen::Vector4d::Zero();
  Eigen::Matrix4d cov_z = Eigen::Matrix4d::Zero();
  for (int k = 0; k < n; ++k) {
    ASSERT_TRUE(env->ResetTo(kState).has_value());
    env->Step(std::vector<double>{1}, rng, obs);
    // Whitened residual: N(0, I) if the model is the sampling distribution.
    const Eigen::Vector4d z = l.triangularView<Eigen::Lower>().solve(
        Eigen::Vector4d(obs.data()) - g.mean);
    mean_z += z;
    cov_z += z * z.transpose();
  }
  mean_z /= n;
  cov_z /= n;
  const double se = 1 / std::sqrt(n);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(mean_z(i), 0, 5 * se);
    for (int j = 0; j < 4; ++j) {
      EXPECT_NEAR(cov_z(i, j), i == j ? 1 : 0,
                  5 * (i == j ? std::sqrt(2.0) : 1) * se);
    }
  }
}

TEST(CartPoleModelTest, OmegaGradientMatchesFiniteDifferences) {
  const auto model = *CartPoleTransitionModel::Create({});
  Rng rng(21);
  const double h = 1e-6;
  for (int action = 0; action < 2; ++action) {
    for (double omega : {2.0, 8.0, 25.0}) {
      // A next state drawn near, but not at, the mean for a different ω.
      CartPoleState next = CartPoleDeterministicStep(
          kState, CartPoleForceSign(action) * (omega + 0.03));
      for (double& x : next) x += 1e-3 * rng.Normal();
      const std::vector<double> s_next(next.begin(), next.end());
      const std::vector<double> a{double(action)};
      double grad = 0;
      model.LogDensityGradient(StateVector(), a, s_next,
                               std::vector<double>{omega}, {&grad, 1});
      const double fd = (model.LogDensity(StateVector(), a, s_next,
                                          std::vector<double>{omega + h}) -
                         model.LogDensity(StateVector(), a, s_next,
                                          std::vector<double>{omega - h})) /
                        (2 * h);
      EXPECT_NEAR(grad, fd, 1e-4 * std::max(1.0, std::abs(fd)))
          << action << " " << omega;
    }
  }
}

TEST(CartPoleModelTest, PreparedEvaluationEqualsTheDirectOne) {
  const auto model = *CartPoleTransitionModel::Create({});
  Rng rng(31);
  const size_t n = 50;
  std::vector<double> states(4 * n), next(4 * n);
  for (size_t i = 0; i < n; ++i) {
    CartPoleState s;
    for (double& x : s) x = 0.1 * rng.Normal();
    const CartPoleState s2 =
        CartPoleDeterministicStep(s, 7.0 * (rng.Uniform() < 0.5 ? 1 : -1));
    for (int k = 0; k < 4; ++k) {
      states[4 * i + k] = s[k];
      next[4 * i + k] = s2[k] + 1e-3 * rng.Normal();
    }
  }
  const auto prepared = model.Prepare(states, next, n);
  for (size_t i = 0; i < n; ++i) {
    for (double action : {0.0, 1.0}) {
      const std::vector<double> a{action}, omega{6.5};
      double g_direct = 0, g_prepared = 0;
      const double direct = model.LogDensityGradient(
          std::span<const double>(states).subspan(4 * i, 4), a,
          std::span<const double>(next).subspan(4 * i, 4), omega,
          {&g_direct, 1});
      const double fast =
          prepared->LogDensityGradient(i, a, omega, {&g_prepared, 1});
      EXPECT_NEAR(fast, direct, 1e-7 * std::max(1.0, std::abs(direct)));
      EXPECT_NEAR(g_prepared, g_direct,
                  1e-7 * std::max(1.0, std::abs(g_direct)));
    }
  }
}

TEST(CartPoleModelTest, BlockEvaluationEqualsThePerSampleOne) {
  const auto model = *CartPoleTransitionModel::Create({});
  Rng rng(32);
  const size_t n = 45, first = 5, total = n + 7;
  std::vector<double> states(4 * total), next(4 * total), actions(n);
  for (size_t i = 0; i < total; ++i) {
    CartPoleState s;
    for (double& x : s) x = 0.1 * rng.Normal();
    const CartPoleState s2 = CartPoleDeterministicStep(s, 7.0);
    for (int k = 0; k < 4; ++k) {
      states[4 * i + k] = s[k];
      next[4 * i + k] = s2[k] + 1e-3 * rng.Normal();
    }
  }
  for (double& a : actions) a = rng.Uniform() < 0.5 ? 0.0 : 1.0;
  const auto prepared = model.Prepare(states, next, total);
  const std::vector<double> omega{6.5};
  const SampleColumns columns{actions.data(), n, n, 1};
  std::vector<double> ll(n), grad(n), ll_reference(n), grad_reference(n);
  prepared->LogDensityGradientBlock(first, columns, omega, ll, grad);
  prepared->PreparedTransitions::LogDensityGradientBlock(
      first, columns, omega, ll_reference, grad_reference);
  for (size_t j = 0; j < n; ++j) {
    EXPECT_NEAR(ll[j], ll_reference[j],
                1e-12 * std::max(1.0, std::abs(ll_reference[j])));
    EXPECT_NEAR(grad[j], grad_reference[j],
                1e-12 * std::max(1.0, std::abs(grad_reference[j])));
  }
}

TEST(CartPoleModelTest, RejectsAModelWithoutStateNoise) {
  const auto model = CartPoleTransitionModel::Create({.state_noise_std = 0});
  ASSERT_FALSE(model.has_value());
  EXPECT_NE(model.error().message().find("state_noise_std"), std::string::npos);
}

}  // namespace
}  // namespace remps
