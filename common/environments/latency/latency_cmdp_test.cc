#include "common/environments/latency/latency_cmdp.h"

#include <gtest/gtest.h>
#include <time.h>

#include <chrono>
#include <cmath>

#include "common/registry/registry.h"

namespace remps {
namespace {

std::unique_ptr<LatencyCmdp> Latency(LatencyParams params) {
  auto made = LatencyCmdp::Create(params);
  EXPECT_TRUE(made) << made.error().message();
  return std::move(*made);
}

config::EnvironmentConfig Registered(std::map<std::string, double> params) {
  config::EnvironmentConfig env;
  env.mutable_registered()->set_name("latency");
  for (const auto& [k, v] : params)
    (*env.mutable_registered()->mutable_params())[k] = v;
  return env;
}

double ThreadCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return now.tv_sec + now.tv_nsec * 1e-9;
}

TEST(LatencyCmdpTest, FollowsItsEquationStepByStep) {
  auto env = Latency({.step_wait_ms = 0,
                      .noise_std = 0.2,
                      .start_std = 0.5,
                      .episode_length = 6,
                      .initial_gain = 0.3});
  Rng rng(11), mirror(11);
  double x = 0;
  env->Reset(rng, {&x, 1});
  double expected = 0.5 * mirror.Normal();
  EXPECT_DOUBLE_EQ(x, expected);
  const double actions[] = {1, 0, 0, 1, 1, 0};
  for (int t = 0; t < 6; ++t) {
    const StepOutcome out = env->Step({&actions[t], 1}, rng, {&x, 1});
    expected += (actions[t] == 1 ? 0.3 : -0.3) + 0.2 * mirror.Normal();
    EXPECT_DOUBLE_EQ(x, expected) << "step " << t;
    EXPECT_DOUBLE_EQ(out.reward, -expected * expected) << "step " << t;
    EXPECT_EQ(out.kind, t == 5 ? StepKind::kTimeLimit : StepKind::kRunning);
  }
  EXPECT_FALSE(env->episode_running());
}

// Waiting and computing change when a step ends, never what it computes.
TEST(LatencyCmdpTest, TheWaitAndTheComputationLeaveTheEpisodeUnchanged) {
  auto fast = Latency({.step_wait_ms = 0, .episode_length = 20});
  auto slow =
      Latency({.step_wait_ms = 2, .step_cpu_ms = 1, .episode_length = 20});
  Rng a(5), b(5);
  double xa, xb;
  fast->Reset(a, {&xa, 1});
  slow->Reset(b, {&xb, 1});
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = ThreadCpuSeconds();
  for (int t = 0; t < 20; ++t) {
    const double action = t % 2;
    const StepOutcome oa = fast->Step({&action, 1}, a, {&xa, 1});
    const StepOutcome ob = slow->Step({&action, 1}, b, {&xb, 1});
    ASSERT_EQ(xa, xb);
    ASSERT_EQ(oa.reward, ob.reward);
  }
  // Lower bounds only: a sleep and a busy loop on the thread's own CPU clock
  // take at least what they are asked for.
  EXPECT_GE(std::chrono::steady_clock::now() - start,
            std::chrono::milliseconds(20 * 3));
  EXPECT_GE(ThreadCpuSeconds() - cpu_start, 20 * 1e-3);
}

TEST(LatencyCmdpTest, TheExactModelIsTheStepsDensity) {
  auto model = LatencyTransitionModel::Create({.noise_std = 0.25});
  ASSERT_TRUE(model);
  const double s = 0.4, s_next = 0.9, omega = 0.3;
  for (const double a : {0.0, 1.0}) {
    const double mean = s + (a == 1 ? omega : -omega);
    const double z = (s_next - mean) / 0.25;
    const double expected = -0.5 * z * z - std::log(0.25 * std::sqrt(2 * M_PI));
    double grad = 0;
    EXPECT_NEAR((*model)->LogDensityGradient({&s, 1}, {&a, 1}, {&s_next, 1},
                                             {&omega, 1}, {&grad, 1}),
                expected, 1e-12);
    const double h = 1e-6, up = omega + h, down = omega - h;
    const double numeric =
        ((*model)->LogDensity({&s, 1}, {&a, 1}, {&s_next, 1}, {&up, 1}) -
         (*model)->LogDensity({&s, 1}, {&a, 1}, {&s_next, 1}, {&down, 1})) /
        (2 * h);
    EXPECT_NEAR(grad, numeric, 1e-6) << "action " << a;
  }
}

TEST(LatencyCmdpTest, IsRegisteredWithItsExactModelAndRefusesBadGains) {
  auto env = MakeEnvironment(Registered({{"step_wait_ms", 0}}));
  ASSERT_TRUE(env) << env.error().message();
  EXPECT_EQ((*env)->spec().configuration_space.names[0], "gain");
  EXPECT_EQ((*env)->configuration()[0], 0.2);
  EXPECT_TRUE(MakeExactModel(Registered({})));
  const auto refused =
      MakeEnvironment(Registered({{"min_gain", 0.5}, {"max_gain", 0.4}}));
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message().find("min_gain"), std::string::npos)
      << refused.error().message();
  EXPECT_FALSE(LatencyCmdp::Create({.initial_gain = 2.0}));
  EXPECT_FALSE(LatencyCmdp::Create({.step_wait_ms = -1}));
}

}  // namespace
}  // namespace remps
