#include "render/frame_clock.hpp"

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

std::int64_t frame_count(double duration_s, double fps) {
  return static_cast<std::int64_t>(std::ceil(duration_s * fps - kTimeTolerance_s * fps));
}

}  // namespace quadsim
