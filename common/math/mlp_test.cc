#include "common/math/mlp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace remps {
namespace {

TEST(MlpTest, RejectsNonPositiveWidths) {
  const auto mlp = Mlp::Create(3, {0}, 2);
  ASSERT_FALSE(mlp.has_value());
  EXPECT_NE(mlp.error().message().find("layer 1 has width 0"),
            std::string::npos);
}

TEST(MlpTest, WithoutHiddenLayersIsAffine) {
  auto mlp = *Mlp::Create(2, {}, 1);
  ASSERT_EQ(mlp.num_params(), 3);
  const std::vector<double> theta = {2.0, -1.0, 0.5};  // W = [2, -1], b = 0.5
  mlp.SetParams(theta);
  const std::vector<double> x = {3.0, 4.0};
  double y = 0;
  mlp.Forward(x, {&y, 1});
  EXPECT_DOUBLE_EQ(y, 2.0 * 3.0 - 4.0 + 0.5);
}

TEST(MlpTest, BackwardMatchesFiniteDifferences) {
  auto mlp = *Mlp::Create(3, {5, 4}, 2);
  Rng rng(11);
  mlp.InitRandom(rng, 1.0);
  std::vector<double> theta(mlp.params().begin(), mlp.params().end());
  for (double& t : theta) t += 0.1 * rng.Normal();
  mlp.SetParams(theta);
  const std::vector<double> x = {0.3, -0.7, 1.1};
  const std::vector<double> dy = {0.8, -1.3};  // gradient of L = dy·y
  std::vector<double> y(2), grad(mlp.num_params(), 0.0);
  mlp.Forward(x, y);
  mlp.Backward(dy, grad);
  auto loss = [&](const std::vector<double>& t) {
    auto copy = mlp;
    copy.SetParams(t);
    std::vector<double> out(2);
    copy.Forward(x, out);
    return dy[0] * out[0] + dy[1] * out[1];
  };
  const double h = 1e-6;
  for (int i = 0; i < mlp.num_params(); ++i) {
    auto plus = theta, minus = theta;
    plus[i] += h;
    minus[i] -= h;
    EXPECT_NEAR(grad[i], (loss(plus) - loss(minus)) / (2 * h), 1e-7)
        << "param " << i;
  }
}

Mlp RandomMlp(const std::vector<int>& hidden, uint64_t seed) {
  auto mlp = *Mlp::Create(3, hidden, 2);
  Rng rng(seed);
  mlp.InitRandom(rng, 1.0);
  std::vector<double> theta(mlp.params().begin(), mlp.params().end());
  for (double& t : theta) t += 0.1 * rng.Normal();
  mlp.SetParams(theta);
  return mlp;
}

TEST(MlpTest, InputGradientMatchesFiniteDifferences) {
  for (const std::vector<int>& hidden :
       {std::vector<int>{}, std::vector<int>{6}, std::vector<int>{5, 4}}) {
    const Mlp mlp = RandomMlp(hidden, 3);
    MlpWorkspace ws;
    const std::vector<double> x = {0.3, -0.7, 1.1}, dy = {0.8, -1.3};
    std::vector<double> y(2), dx(3);
    mlp.Forward(x, y, ws);
    mlp.InputGradient(dy, ws, dx);
    auto loss = [&](std::vector<double> at) {
      std::vector<double> out(2);
      MlpWorkspace scratch;
      mlp.Forward(at, out, scratch);
      return dy[0] * out[0] + dy[1] * out[1];
    };
    const double h = 1e-6;
    for (int i = 0; i < 3; ++i) {
      auto plus = x, minus = x;
      plus[i] += h;
      minus[i] -= h;
      EXPECT_NEAR(dx[i], (loss(plus) - loss(minus)) / (2 * h), 1e-7)
          << hidden.size() << " hidden layers, input " << i;
    }
  }
}

TEST(MlpTest, FirstPreActivationPathAgreesWithTheFullForward) {
  const Mlp mlp = RandomMlp({5, 4}, 5);
  const std::vector<double> x = {0.2, 0.4, -0.9};
  std::vector<double> z(mlp.first_width());
  const auto w = mlp.weights(0);
  const auto b = mlp.bias(0);
  for (int r = 0; r < mlp.first_width(); ++r) {
    z[r] = b[r];
    for (int c = 0; c < 3; ++c) z[r] += w[r * 3 + c] * x[c];
  }
  MlpWorkspace full, partial;
  std::vector<double> y_full(2), y_partial(2), dz(mlp.first_width()), dx(3),
      dy = {1.5, -0.5};
  mlp.Forward(x, y_full, full);
  mlp.ForwardFromFirstPreActivation(z, y_partial, partial);
  EXPECT_NEAR(y_full[0], y_partial[0], 1e-12);
  EXPECT_NEAR(y_full[1], y_partial[1], 1e-12);
  mlp.FirstPreActivationGradient(dy, partial, dz);
  mlp.InputGradient(dy, full, dx);
  for (int c = 0; c < 3; ++c) {
    double via_z = 0;
    for (int r = 0; r < mlp.first_width(); ++r) via_z += w[r * 3 + c] * dz[r];
    EXPECT_NEAR(via_z, dx[c], 1e-12);
  }
}

TEST(MlpTest, BatchedPassesEqualTheSumOfSingleOnes) {
  const Mlp mlp = RandomMlp({6, 3}, 9);
  Eigen::MatrixXd x(3, 4), dy(2, 4), y;
  x << 0.1, -0.2, 0.3, 1.0, 0.5, 0.6, -0.7, 0.0, -1.0, 0.2, 0.4, 0.9;
  dy << 1, 0, -1, 0.5, 0.3, 2, 0, -0.4;
  MlpBatchWorkspace batch;
  mlp.ForwardBatch(x, y, batch);
  std::vector<double> batch_grad(mlp.num_params(), 0.0),
      single_grad(mlp.num_params(), 0.0);
  mlp.BackwardBatch(dy, batch, batch_grad);
  for (int j = 0; j < 4; ++j) {
    std::vector<double> xj(x.col(j).data(), x.col(j).data() + 3), yj(2);
    mlp.Forward(xj, yj);
    EXPECT_NEAR(yj[0], y(0, j), 1e-12);
    EXPECT_NEAR(yj[1], y(1, j), 1e-12);
    mlp.Backward({dy.col(j).data(), 2}, single_grad);
  }
  for (int i = 0; i < mlp.num_params(); ++i)
    EXPECT_NEAR(batch_grad[i], single_grad[i], 1e-12) << "param " << i;
}

}  // namespace
}  // namespace remps

namespace remps {
namespace {

TEST(MlpDeathTest, ParametersOfTheWrongSizeDie) {
  Mlp mlp = *Mlp::Create(2, {3}, 1);
  std::vector<double> theta(mlp.num_params() + 1, 0.0);
  EXPECT_DEATH(mlp.SetParams(theta), "theta.size\\(\\) == params_.size\\(\\)");
}

}  // namespace
}  // namespace remps
