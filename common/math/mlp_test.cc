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

}  // namespace
}  // namespace remps
