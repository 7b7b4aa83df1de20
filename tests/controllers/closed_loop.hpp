#pragma once
// Closed-loop flight on the analytical backend for the specification tests: truth
// measurements, control at its own rate, mixer, motor lag and an integrator passed in
// (newton_euler::step by default), following docs/engine.md's "One tick" without sensors,
// contacts or ground. Porting to Bullet means passing a different Integrator.

#include <functional>
#include <vector>

#include "quadsim/controllers/interface.hpp"
#include "quadsim/controllers/reference.hpp"
#include "quadsim/models/airframe.hpp"
#include "quadsim/models/force_model.hpp"
#include "quadsim/models/rigid_body.hpp"

namespace quadsim::testing {

inline constexpr double kGravity_m_s2 = 9.81;

// (reference, measurement, control period [s]) -> U; wraps a controller with its state.
using Controller = std::function<ControlInput(const Reference&, const FlightMeasurement&, double)>;
using Integrator = std::function<RigidBodyState(const AirframeParams&, const Eigen::Vector3d& g_W,
                                                const RigidBodyState&, const RotorState&, double)>;

struct LoopTiming {
  double physics_dt_s = 1e-3;   // 1 kHz physics
  int physics_per_control = 2;  // 500 Hz control
  double duration_s = 15.0;
};

// One row per physics tick, at the start of the tick.
struct FlightLog {
  std::vector<double> t_s;
  std::vector<Eigen::Vector3d> p_W;
  std::vector<EulerAngles> eta;
  std::vector<Reference> ref;
  std::vector<ControlInput> U;  // the command in force during the tick
};

// Flies from `initial` with the rotors spinning at hover speed.
FlightLog fly(const AirframeParams& airframe, const RigidBodyState& initial, const ReferenceSpec& reference,
              const Controller& controller, const LoopTiming& timing, const Integrator& integrator);
FlightLog fly(const AirframeParams& airframe, const RigidBodyState& initial, const ReferenceSpec& reference,
              const Controller& controller, const LoopTiming& timing = {});

// A linear prediction's samples: y' = f(t, y) from y(0) = 0 by RK4 at step h, and y[0]
// at each of the times t_s (ascending), for comparing a closed loop with its model.
template <class State, class Rate>
std::vector<double> predicted_first_state(Rate&& f, const std::vector<double>& t_s, double h = 1e-4) {
  std::vector<double> out;
  State y = State::Zero();
  double t = 0.0;
  for (const double until : t_s) {
    for (; t < until - 1e-12; t += h) {
      const State k1 = f(t, y), k2 = f(t, y + h / 2 * k1), k3 = f(t, y + h / 2 * k2), k4 = f(t, y + h * k3);
      y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    out.push_back(y[0]);
  }
  return out;
}

// Truth measurement of a rigid-body state at time t.
FlightMeasurement truth_measurement(const RigidBodyState& s, double t_s);

// Column extractors for the metrics.
std::vector<double> position_column(const FlightLog& log, int axis);
std::vector<double> reference_position_column(const FlightLog& log, int axis);
std::vector<double> attitude_column(const FlightLog& log, int axis);
std::vector<double> reference_attitude_column(const FlightLog& log, int axis);

}  // namespace quadsim::testing
