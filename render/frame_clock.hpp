#pragma once
// Video frames from sim time, independent of the physics step. Frame k shows the state at
// t_k = k / fps; a run over [0, T) yields exactly frame_count(T, fps) frames.

#include <cstdint>

namespace quadsim {

class FrameClock {
 public:
  explicit FrameClock(double fps);  // throws std::invalid_argument unless fps > 0

  // How many frames fall due at sim time t_s and were not taken yet; marks them taken.
  // Call it with the state at t_s before each physics step (t = 0, dt, 2 dt, ...). It
  // returns more than 1 only when a step is longer than a frame: repeat the frame then.
  int take_due(double t_s);

  // The first tick >= from_tick (at t = tick * dt_s) at which take_due would return a
  // frame: where an observer of the simulation next needs to look.
  std::int64_t first_tick_due(std::int64_t from_tick, double dt_s) const;

  std::int64_t frames_taken() const { return next_frame_; }
  double fps() const { return fps_; }
  double frame_time_s(std::int64_t frame) const { return static_cast<double>(frame) / fps_; }

 private:
  double fps_;
  std::int64_t next_frame_ = 0;
};

// Frames in a run of duration_s: those with t_k in [0, duration_s).
std::int64_t frame_count(double duration_s, double fps);

}  // namespace quadsim
