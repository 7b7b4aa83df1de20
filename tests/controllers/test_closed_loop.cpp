// Closed-loop specification tests on the analytical backend (issue 4's table): the
// paper's S1-S6 with both controllers, and the +-20 % mass-error robustness runs.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include "closed_loop.hpp"
#include "quadsim/controllers/fuzzy_controller.hpp"
#include "quadsim/controllers/metrics.hpp"
#include "quadsim/controllers/pd.hpp"
#include "quadsim/scenario/config/config_files.hpp"
#include "quadsim/world/assets.hpp"

namespace quadsim::testing {
namespace {

const std::string kRules = asset_path("rules").string() + "/";

enum class Kind { pd, fuzzy };

// A controller for the airframe the controller believes in, with its state captured.
Controller make_controller(Kind kind, const AirframeParams& believed) {
  if (kind == Kind::pd) {
    const PdConfig config = pd_config_from_design(load_pd_design(kRules + "pd.yaml"), believed, kGravity_m_s2);
    return [config, state = PdState{}](const Reference& r, const FlightMeasurement& m, double dt) mutable {
      return pd_step(r, m, state, config, dt);
    };
  }
  const FuzzyConfig config = load_fuzzy_config(kRules + "fuzzy.yaml", believed, kGravity_m_s2);
  return [config, state = FuzzyState{}](const Reference& r, const FlightMeasurement& m, double dt) mutable {
    return fuzzy_step(r, m, state, config, dt);
  };
}

RigidBodyState hovering_at(double z_m) {
  RigidBodyState s;
  s.p_W.z() = z_m;
  return s;
}

struct StepRun {
  StepMetrics metrics;
  double altitude_excursion_m;  // max |z - z_d| (position steps) [m]
};

// Step on `axis` (0 x, 1 y, 2 z) of the AxisReference, flown with the given controller.
StepRun run_step(Kind kind, int axis, double mass_factor = 1.0) {
  AxisReference ref;
  RigidBodyState start;
  if (axis == 2) {
    ref.z = StepSignal{1.0, 0.0, 5.0};  // S1
  } else {
    ref.z = 5.0;  // S2, S3: hold 5 m, step at t = 3 s
    (axis == 0 ? ref.x : ref.y) = StepSignal{3.0, 0.0, 5.0};
    start = hovering_at(5.0);
  }
  const AirframeParams airframe = luukkonen2011();
  AirframeParams believed = airframe;
  believed.mass_kg *= mass_factor;
  const FlightLog log = fly(airframe, start, ref, make_controller(kind, believed));
  StepRun run;
  run.metrics = step_metrics(log.t_s, reference_position_column(log, axis), position_column(log, axis));
  const std::vector<double> z = position_column(log, 2);
  run.altitude_excursion_m = 0.0;
  if (axis != 2)
    for (double zi : z) run.altitude_excursion_m = std::max(run.altitude_excursion_m, std::abs(zi - 5.0));
  return run;
}

// S4-S6: 1 rad sine at 1 rad/s on one attitude axis (0 roll, 1 pitch, 2 yaw), altitude held.
TrackingMetrics run_attitude_sine(Kind kind, int axis) {
  AxisReference ref;
  ref.attitude_direct = true;
  ref.z = 5.0;
  const SineSignal sine{1.0, 1.0, 0.0, 0.0};
  (axis == 0 ? ref.phi : axis == 1 ? ref.theta : ref.psi) = sine;
  LoopTiming timing;
  timing.duration_s = 10.5;
  const FlightLog log = fly(luukkonen2011(), hovering_at(5.0), ref, make_controller(kind, luukkonen2011()), timing);
  return tracking_metrics(log.t_s, reference_attitude_column(log, axis), attitude_column(log, axis), 2.0, 10.0);
}

const char* name(Kind k) { return k == Kind::pd ? "PD" : "fuzzy"; }

void print(Kind kind, const char* scenario, const StepRun& r) {
  std::cout << name(kind) << " " << scenario << ": rise " << r.metrics.rise_time_s << " s, settling "
            << r.metrics.settling_time_s << " s, overshoot " << r.metrics.overshoot_percent << " %, sse "
            << r.metrics.steady_state_error << " m, altitude excursion " << r.altitude_excursion_m << " m\n";
}

class ClosedLoop : public ::testing::TestWithParam<Kind> {};

TEST_P(ClosedLoop, S1AltitudeStep) {
  const StepRun r = run_step(GetParam(), 2);
  print(GetParam(), "S1", r);
  EXPECT_LE(r.metrics.overshoot_percent, 5.0);
  EXPECT_LE(r.metrics.settling_time_s, GetParam() == Kind::pd ? 5.0 : 7.0);
  EXPECT_LE(r.metrics.steady_state_error, 0.005);
}

TEST_P(ClosedLoop, S2S3PositionSteps) {
  for (int axis : {0, 1}) {
    const StepRun r = run_step(GetParam(), axis);
    print(GetParam(), axis == 0 ? "S2" : "S3", r);
    EXPECT_LE(r.metrics.overshoot_percent, 10.0) << "axis " << axis;
    EXPECT_LE(r.metrics.settling_time_s, 6.0) << "axis " << axis;
    EXPECT_LE(r.metrics.steady_state_error, 0.02) << "axis " << axis;
    EXPECT_LE(r.altitude_excursion_m, 0.15) << "axis " << axis;
  }
}

TEST_P(ClosedLoop, S4S6AttitudeSines) {
  const double limit = GetParam() == Kind::pd ? 0.05 : 0.10;
  for (int axis : {0, 1, 2}) {
    const TrackingMetrics m = run_attitude_sine(GetParam(), axis);
    std::cout << name(GetParam()) << " S"
              << (axis == 1   ? 4
                  : axis == 0 ? 5
                              : 6)
              << ": rms " << m.rms_error << " rad, max " << m.max_error << " rad\n";
    EXPECT_LE(m.rms_error, limit) << "axis " << axis;
  }
}

TEST_P(ClosedLoop, MassErrorStillSettles) {
  for (double factor : {0.8, 1.2})
    for (int axis : {2, 0, 1}) {
      const StepRun r = run_step(GetParam(), axis, factor);
      std::cout << "mass x" << factor << " ";
      print(GetParam(), axis == 2 ? "S1" : axis == 0 ? "S2" : "S3", r);
      EXPECT_LE(r.metrics.steady_state_error, 0.05) << "mass factor " << factor << ", axis " << axis;
    }
}

TEST_P(ClosedLoop, RerunsAreBitIdentical) {
  AxisReference ref;
  ref.z = 5.0;
  ref.x = StepSignal{0.5, 0.0, 2.0};
  LoopTiming timing;
  timing.duration_s = 3.0;
  const auto run = [&] {
    return fly(luukkonen2011(), hovering_at(5.0), ref, make_controller(GetParam(), luukkonen2011()), timing);
  };
  const FlightLog a = run(), b = run();
  ASSERT_EQ(a.t_s.size(), b.t_s.size());
  for (std::size_t i = 0; i < a.t_s.size(); ++i) {
    ASSERT_EQ(a.p_W[i], b.p_W[i]) << "tick " << i;
    ASSERT_EQ(a.U[i], b.U[i]) << "tick " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Controllers, ClosedLoop, ::testing::Values(Kind::pd, Kind::fuzzy),
                         [](const ::testing::TestParamInfo<Kind>& info) { return std::string(name(info.param)); });

}  // namespace
}  // namespace quadsim::testing
