#pragma once
// Bullet against the analytical model: the same config, inputs and initial states run
// through both backends in lockstep, and every vehicle's trajectories compared at the
// same ticks as they go (so a flight of any length is compared in bounded memory). With
// the same force model, motors and inputs on both sides, the gap measures the
// integrators (Bullet's semi-implicit Euler against RK4), so it shrinks linearly with dt.

#include <functional>
#include <optional>
#include <vector>

#include "quadsim/engine/input.hpp"
#include "quadsim/engine/sim.hpp"

namespace quadsim {

struct DeviationStats {
  double max = 0.0;  // over the compared samples
  double rms = 0.0;
};

// One vehicle at one compared tick: a = Bullet, b = analytical.
struct DeviationSample {
  double t_s = 0.0;
  int vehicle = 0;
  double position_m = 0.0;       // |p_a - p_b| [m]
  double velocity_m_s = 0.0;     // |v_a - v_b| [m/s]
  double attitude_rad = 0.0;     // angle of R_a^T R_b [rad]
  double body_rate_rad_s = 0.0;  // |w_a - w_b| [rad/s]
};

DeviationSample deviation(double t_s, int vehicle, const RigidBodyState& a, const RigidBodyState& b);

struct TrajectoryDeviation {
  DeviationStats position_m, velocity_m_s, attitude_rad, body_rate_rad_s;
  std::size_t samples = 0;
};

// Max and RMS of a stream of samples of one vehicle.
class DeviationAccumulator {
 public:
  void add(const DeviationSample& s);
  TrajectoryDeviation result() const;

 private:
  struct Stat {
    double max = 0.0, sum_sq = 0.0;
    void add(double x);
    DeviationStats stats(std::size_t n) const;
  };
  Stat position_, velocity_, attitude_, body_rate_;
  std::size_t n_ = 0;
};

struct BackendComparison {
  std::vector<TrajectoryDeviation> deviation;  // per vehicle, over the ticks both backends reached
  RunStatus bullet_status, analytical_status;
  // The first contact between two vehicles on Bullet, where the comparison stopped: the
  // analytical backend has no contacts, so beyond it the two no longer fly the same flight.
  std::optional<ContactEvent> vehicle_contact;
};

// Fresh inputs, one per vehicle, for each run (controllers keep state).
using InputFactory = std::function<std::vector<InputSource>()>;
using DeviationSink = std::function<void(const DeviationSample&)>;

// Runs the two models (the same config but the backend; same physics rate) side by side
// for duration_s, comparing every vehicle at t = 0 and every compare_every_ticks-th tick
// while both run, until two vehicles touch on Bullet; each sample also goes to `sink`.
// Start in the air: the analytical backend has no ground. Throws std::invalid_argument if
// the models' rates differ.
BackendComparison compare_backends(const SimModel& bullet, const SimModel& analytical, const InputFactory& make_inputs,
                                   double duration_s, int compare_every_ticks, const DeviationSink& sink = {});

}  // namespace quadsim
