// The learning environments' C++ core (scenario/learn/env.hpp), also under the sanitizers: an
// episode truncates at the scenario's duration, a crash terminates with the penalty,
// actions are clipped to the documented bounds, and a VecEnv's results are a sequential
// Env's for 1, 2 and 3 worker threads, auto-resets included.

#include <gtest/gtest.h>

#include "quadsim/scenario/learn/env.hpp"
#include "quadsim/world/assets.hpp"

namespace quadsim {
namespace {

Scenario hover() { return load_scenario(asset_path("scenarios/envs/hover.yaml")); }

constexpr Action kHover{620.6, 620.6, 620.6, 620.6};

TEST(Env, TruncatesAtTheDurationAndACrashTerminatesWithThePenalty) {
  Env env(hover(), {});
  Observation o = env.reset(1);
  EXPECT_EQ(o[6], 1.0);  // q_WB = identity at the start
  StepResult r;
  int steps = 0;
  do {
    r = env.step(kHover, o);
    ++steps;
  } while (!r.terminated && !r.truncated);
  EXPECT_TRUE(r.truncated);
  EXPECT_EQ(steps, 500);  // 5 s at 100 Hz
  env.reset(1);
  do {
    r = env.step({0, 0, 0, 0}, o);
  } while (!r.terminated && !r.truncated);
  EXPECT_TRUE(r.terminated);
  EXPECT_LT(r.reward, -10.0);
  EXPECT_LT(env.session().data().t_s, 1.0);  // rotors stopped from 1 m
}

TEST(Env, ActionsAreClippedToTheBoundsAndMustBeFinite) {
  Env env(hover(), {});
  const ActionBounds b = action_bounds(env.session().model(), env.options());
  const double w_max = env.session().model().config.vehicles[0].airframe.motor.w_max_rad_s;
  EXPECT_EQ(b.high[0], w_max);
  Observation o = env.reset(1);
  env.step({2 * w_max, -5, w_max, w_max}, o);
  EXPECT_EQ(env.session().data().w_cmd_rad_s[0][0], w_max);
  EXPECT_EQ(env.session().data().w_cmd_rad_s[0][1], 0.0);
  EXPECT_THROW(env.step({std::nan(""), 0, 0, 0}, o), std::invalid_argument);
}

// 4 envs for 600 steps with actions about hover that end some episodes early.
std::vector<double> vec_trace(int threads) {
  VecEnv vec(hover(), {}, 4, threads);
  vec.reset(9);
  std::vector<double> trace;
  for (int t = 0; t < 600; ++t) {
    for (std::size_t i = 0; i < vec.actions().size(); ++i) {
      const double env = double(i / kActionSize);  // the same for each rotor of an env
      vec.actions()[i] = 620.6 * (1.0 + 0.2 * std::sin(0.05 * t * (env + 1.0)));
    }
    vec.step();
    trace.insert(trace.end(), vec.observations().begin(), vec.observations().end());
    trace.insert(trace.end(), vec.rewards().begin(), vec.rewards().end());
    for (std::size_t i = 0; i < 4; ++i) trace.push_back(vec.terminated()[i] + 2 * vec.truncated()[i]);
  }
  return trace;
}

TEST(VecEnv, ResultsAreASequentialEnvsForAnyThreadCount) {
  const std::vector<double> one = vec_trace(1);
  EXPECT_EQ(vec_trace(2), one);
  EXPECT_EQ(vec_trace(3), one);
  // Env 2 alone, reset with seed 9 + 2, then without a seed at each episode's end.
  Env env(hover(), {});
  Observation o = env.reset(11);
  int ends = 0;
  for (int t = 0; t < 600; ++t) {
    const double a = 620.6 * (1.0 + 0.2 * std::sin(0.05 * t * 3.0));
    const StepResult r = env.step({a, a, a, a}, o);
    if (r.terminated || r.truncated) {
      o = env.reset();
      ++ends;
    }
    const std::size_t row = static_cast<std::size_t>(t) * (4 * kObservationSize + 8);
    for (std::size_t k = 0; k < kObservationSize; ++k) ASSERT_EQ(one[row + 2 * kObservationSize + k], o[k]) << t;
    ASSERT_EQ(one[row + 4 * kObservationSize + 2], r.reward) << t;
  }
  EXPECT_GT(ends, 0);
}

}  // namespace
}  // namespace quadsim
