#include <gtest/gtest.h>

#include "quadsim/render/frame_clock.hpp"
#include "quadsim/render/rotor_spin.hpp"

namespace quadsim {
namespace {

// Steps a run of `steps` physics ticks of dt_s, sampling before each step.
std::int64_t frames_of_run(double fps, double dt_s, int steps, bool accumulate) {
  FrameClock clock(fps);
  std::int64_t frames = 0;
  double t_s = 0.0;
  for (int i = 0; i < steps; ++i) {
    frames += clock.take_due(accumulate ? t_s : i * dt_s);
    t_s += dt_s;
  }
  EXPECT_EQ(frames, clock.frames_taken());
  return frames;
}

TEST(FrameClock, TenSecondsAtThirtyFpsGiveExactly300Frames) {
  EXPECT_EQ(frames_of_run(30.0, 1e-3, 10000, false), 300);
  EXPECT_EQ(frames_of_run(30.0, 1e-3, 10000, true), 300);  // t += dt drifts by ulps
  EXPECT_EQ(frames_of_run(30.0, 1.0 / 240.0, 2400, true), 300);
  EXPECT_EQ(frames_of_run(30.0, 7e-3, 1429, true), 300);  // a step that does not divide the frame period
  EXPECT_EQ(frame_count(10.0, 30.0), 300);
  EXPECT_EQ(frame_count(1.5, 30.0), 45);
}

TEST(FrameClock, StepsLongerThanAFrameRepeatFrames) {
  FrameClock clock(30.0);
  EXPECT_EQ(clock.take_due(0.0), 1);
  EXPECT_EQ(clock.take_due(0.1), 3);  // frames at 1/30, 2/30, 3/30
  EXPECT_EQ(clock.take_due(0.1), 0);
  EXPECT_DOUBLE_EQ(clock.frame_time_s(3), 0.1);
}

TEST(RotorSpin, VisualStepNeverReachesTheAliasingLimit) {
  const double frame_dt_s = 1.0 / 30.0;
  double previous = 0.0;
  for (double w_rad_s = 0.0; w_rad_s <= 2000.0; w_rad_s += 5.0) {
    const double step = visual_rotor_step_rad(w_rad_s, frame_dt_s);
    EXPECT_LT(step, M_PI / kPropellerBlades);
    EXPECT_GE(step, previous);  // faster rotors never look slower
    previous = step;
  }
  // Slow rotors turn at their true rate.
  EXPECT_NEAR(visual_rotor_step_rad(1.0, frame_dt_s), frame_dt_s, 1e-3 * frame_dt_s);
}

TEST(RotorSpin, SpinDirectionsFollowTheRotorLayout) {
  const Eigen::Vector4d start = Eigen::Vector4d::Constant(3.0);  // far enough from 0 and 2 pi not to wrap
  const Eigen::Vector4d next = advance_rotor_angles(start, Eigen::Vector4d::Constant(620.6), 1.0 / 30.0);
  EXPECT_GT(next[0], start[0]);  // 1 CCW
  EXPECT_LT(next[1], start[1]);  // 2 CW
  EXPECT_GT(next[2], start[2]);  // 3 CCW
  EXPECT_LT(next[3], start[3]);  // 4 CW
  const Eigen::Vector4d wrapped =
      advance_rotor_angles(Eigen::Vector4d::Constant(6.2), Eigen::Vector4d::Constant(620.6), 1.0 / 30.0);
  EXPECT_TRUE((wrapped.array() >= 0.0).all() && (wrapped.array() < 2.0 * M_PI).all());
}

}  // namespace
}  // namespace quadsim
