#include "quadsim/render/frame_clock.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace quadsim {
namespace {

// Sim time accumulated as t += dt drifts by a few ulps; a frame time that the clock
// reaches to within this much counts as reached [s].
constexpr double kTimeTolerance_s = 1e-9;

}  // namespace

FrameClock::FrameClock(double fps) : fps_(fps) {
  if (!(fps > 0.0)) throw std::invalid_argument("FrameClock: fps must be > 0");
}

int FrameClock::take_due(double t_s) {
  const auto frames_by_now = static_cast<std::int64_t>(std::floor((t_s + kTimeTolerance_s) * fps_)) + 1;
  const auto due = frames_by_now > next_frame_ ? frames_by_now - next_frame_ : 0;
  next_frame_ += due;
  return static_cast<int>(due);
}

std::int64_t FrameClock::first_tick_due(std::int64_t from_tick, double dt_s) const {
  const auto due_at = [&](std::int64_t tick) {
    const double t_s = static_cast<double>(tick) * dt_s;  // as the simulation computes its time
    return static_cast<std::int64_t>(std::floor((t_s + kTimeTolerance_s) * fps_)) + 1 > next_frame_;
  };
  // The estimate from the next frame's time, then the exact test of take_due around it.
  const double t_next_s = static_cast<double>(next_frame_) / fps_ - kTimeTolerance_s;
  std::int64_t tick = std::max(from_tick, static_cast<std::int64_t>(std::ceil(t_next_s / dt_s)) - 1);
  while (tick > from_tick && due_at(tick - 1)) --tick;
  while (!due_at(tick)) ++tick;
  return tick;
}

std::int64_t frame_count(double duration_s, double fps) {
  return static_cast<std::int64_t>(std::ceil(duration_s * fps - kTimeTolerance_s * fps));
}

}  // namespace quadsim
