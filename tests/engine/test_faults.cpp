// Faults (engine/faults.hpp) against closed forms: a stopped motor spins down as its lag
// says, a thrust loss scales the thrust and the torque exactly, a stuck rotor holds its
// speed, a stuck IMU reads a constant, a bias step adds exactly, a GPS jump moves the
// reported position by the jump and the truth not at all, a lost fix is no fix; the
// conditions start a fault where the closed form of the flight says; bad faults are
// refused by name.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine_test_util.hpp"
#include "quadsim/engine/faults.hpp"
#include "quadsim/models/battery.hpp"
#include "quadsim/models/earth.hpp"
#include "quadsim/models/force_model.hpp"

namespace quadsim {
namespace {

using test::error_of;
using test::hover_input;
using test::run_for;
using test::vehicle;

// Hovering at 10 m on the analytical backend (no ground), exact sensors.
SimConfig hover_config() {
  SimConfig c = test::config_at({0.0, 0.0, 10.0}, Backend::analytical);
  c.world.ground.enabled = false;
  return c;
}

Fault fault(FaultKind kind, double at_s, double end_s = kInf) {
  Fault f;
  f.kind = kind;
  f.timing.at_s = at_s;
  f.timing.end_s = end_s;
  return f;
}

// Steps a model tick by tick, calling `each` after every tick.
template <class Each>
void fly(const SimModel& m, SimData& d, InputSource input, double duration_s, Each&& each) {
  const std::int64_t ticks = ticks_in(m, duration_s);
  for (std::int64_t k = 0; k < ticks; ++k) {
    step(m, d, std::span(&input, 1));
    each();
  }
}

TEST(RotorFaults, AStoppedMotorSpinsDownWithItsLagAndKeepsItsCommand) {
  SimConfig c = hover_config();
  const RotorSpeedTable input = hover_input(c);
  const double w0 = test::hover_speed_rad_s(c);
  c.faults = {fault(RotorStop{3}, 0.5)};
  const test::Run r = run_for(c, input, 1.0);
  const double tau_s = vehicle(c).airframe.motor.time_constant_s;  // no separate spin-down constant
  for (const LogRow& row : r.log) {
    // The fault begins at the tick t = 0.5 s; the row after that tick is the first at w0 e^(-dt/tau).
    const double since_s = row.t_s - 0.5;
    const double expected = since_s <= 0.0 ? w0 : w0 * std::exp(-since_s / tau_s);
    ASSERT_NEAR(row.w_rad_s[2], expected, 1e-9 * w0) << "t = " << row.t_s;
    ASSERT_EQ(row.w_cmd_rad_s[2], w0);  // the controller's command is untouched
    ASSERT_EQ(row.faults_active, since_s > 0.0 ? 1U : 0U) << "t = " << row.t_s;
  }
  ASSERT_EQ(r.data.tick, 1000) << r.data.status.detail << " " << r.log.size();
  EXPECT_EQ(r.data.faults[0].began_s, 0.5);
  EXPECT_FALSE(r.data.faults[0].ended_s);
  // After 25 time constants the rotor is still (e^-25 = 1.4e-11 of hover): its thrust
  // k w^2 is below 1e-16 N.
  const double w3 = r.log.back().w_rad_s[2];
  EXPECT_LT(vehicle(c).airframe.thrust_coeff_N_s2 * w3 * w3, 1e-16);
}

TEST(RotorFaults, AThrustLossScalesThatRotorsThrustAndTorqueExactly) {
  const AirframeParams a = luukkonen2011();
  const RotorVector w(600.0, 610.0, 620.0, 630.0);
  RotorState rotors{w, RotorVector::Zero(), RotorVector(1.0, 0.25, 1.0, 1.0)};
  const BodyWrench got = body_wrench(a, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                     rotors, AirAtBody{});
  const double k = a.thrust_coeff_N_s2, b = a.drag_torque_coeff_Nm_s2, l = a.arm_length_m;
  const RotorVector w2 = w.cwiseProduct(w);
  const double d = 0.25;  // the second propeller keeps a quarter
  EXPECT_NEAR(got.f_W_N.z(), k * (w2[0] + d * w2[1] + w2[2] + w2[3]), 1e-12);
  EXPECT_NEAR(got.tau_B_Nm.x(), l * k * (w2[3] - d * w2[1]), 1e-12);               // Eq. (9), E7
  EXPECT_NEAR(got.tau_B_Nm.y(), l * k * (w2[2] - w2[0]), 1e-12);
  EXPECT_NEAR(got.tau_B_Nm.z(), -b * (w2[0] - d * w2[1] + w2[2] - w2[3]), 1e-15);  // Eq. (7): spins +-+-
  // A propeller gone (fraction 1) carries nothing: the wrench of the three others.
  rotors.thrust_factor = RotorVector(1.0, 0.0, 1.0, 1.0);
  const RotorState without{RotorVector(w[0], 0.0, w[2], w[3]), RotorVector::Zero()};
  const BodyWrench gone = body_wrench(a, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                      rotors, AirAtBody{});
  const BodyWrench three = body_wrench(a, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                       without, AirAtBody{});
  // Only the gyroscopic reaction differs (the rotor still spins), and it is zero at w_B = 0.
  EXPECT_EQ(gone.f_W_N, three.f_W_N);
  EXPECT_EQ(gone.tau_B_Nm, three.tau_B_Nm);
}

TEST(RotorFaults, LosingAPropellerInHoverDropsTheVerticalAccelerationToMinusAQuarterG) {
  SimConfig c = hover_config();
  const RotorSpeedTable input = hover_input(c);
  c.faults = {fault(RotorThrustLoss{1, 1.0}, 0.2)};
  const SimModel m = make_model(c);
  SimData d(m);
  double a_z_after = 0.0;
  fly(m, d, input, 0.201, [&] {
    if (d.tick == 201) a_z_after = d.a_W_m_s2[0].z();
    if (d.tick == 201) { EXPECT_EQ(d.rotors[0].thrust_factor, RotorVector(0.0, 1.0, 1.0, 1.0)); }
    if (d.tick == 200) { EXPECT_EQ(d.rotors[0].thrust_factor, RotorVector::Ones()); }
  });
  // Three rotors of four carry 3/4 of the weight: from rest, level, with the linear drag
  // D, v_z(t) = -(g/4)(m/D)(1 - exp(-D t/m)), so the tick's mean acceleration is v_z(dt)/dt
  // (the tilt the torque starts over one tick changes it by less than 1e-6).
  const AirframeParams& a = vehicle(c).airframe;
  const double m_over_D = a.mass_kg / a.linear_drag_kg_s.z(), dt = 1e-3;
  const double v_z = -(test::gravity_m_s2(c) / 4.0) * m_over_D * (1.0 - std::exp(-dt / m_over_D));
  EXPECT_NEAR(a_z_after, v_z / dt, 1e-6);
}

TEST(RotorFaults, AStuckRotorHoldsItsSpeedWhateverItIsCommandedUntilTheFaultEnds) {
  SimConfig c = hover_config();
  const double w0 = test::hover_speed_rad_s(c);
  vehicle(c).initial.rotor_speeds_rad_s = RotorVector::Constant(w0);
  const RotorSpeedTable input({{0.0, RotorVector::Constant(w0)}, {0.3, RotorVector::Constant(w0)},
                               {0.31, RotorVector::Constant(1.1 * w0)}});
  c.faults = {fault(RotorStuck{2}, 0.2, 0.6)};
  const test::Run r = run_for(c, input, 0.8);
  const double tau_s = vehicle(c).airframe.motor.time_constant_s;
  for (const LogRow& row : r.log) {
    if (row.t_s > 0.2 && row.t_s <= 0.6) { ASSERT_NEAR(row.w_rad_s[1], w0, 1e-12 * w0) << "t = " << row.t_s; }
    if (row.t_s > 0.5 && row.t_s <= 0.6) { ASSERT_GT(row.w_rad_s[0], 1.09 * w0); }
  }
  // Released at 0.6 s, it heads for the command with the motor's lag again.
  const double w_end = r.log.back().w_rad_s[1];
  EXPECT_NEAR(w_end, 1.1 * w0 - 0.1 * w0 * std::exp(-0.2 / tau_s), 1e-9 * w0);
  EXPECT_EQ(r.data.faults[0].ended_s, 0.6);
}

// A vehicle that rolls up: the gyro and the accelerometer change every sample.
SimConfig rolling_config() {
  SimConfig c = hover_config();
  vehicle(c).initial.state.w_B = {0.5, -0.2, 0.1};
  return c;
}

RotorSpeedTable uneven(const SimConfig& c) {
  const double w = test::hover_speed_rad_s(c);
  return RotorSpeedTable({{0.0, RotorVector(w, 1.02 * w, 0.99 * w, 0.97 * w)}});
}

TEST(SensorFaults, AStuckImuReadsTheLastValueBeforeTheFault) {
  SimConfig c = rolling_config();
  c.faults = {fault(ImuStuck{}, 0.3, 0.5)};
  const SimModel m = make_model(c);
  SimData d(m);
  ImuReading before, during_first;
  fly(m, d, uneven(c), 0.7, [&] {
    const ImuReading& imu = d.sensors[0].imu;
    if (d.tick == 300) before = imu;  // sampled at t = 0.299 s, the last nominal sample
    if (d.tick > 300 && d.tick <= 500) {
      ASSERT_EQ(imu.gyro_B_rad_s, before.gyro_B_rad_s) << d.tick;
      ASSERT_EQ(imu.accel_B_m_s2, before.accel_B_m_s2) << d.tick;
    }
    if (d.tick == 502) { ASSERT_NE(imu.gyro_B_rad_s, before.gyro_B_rad_s); }
    if (d.tick == 302) during_first = imu;
  });
  EXPECT_NEAR(during_first.t_s, 0.301, 1e-12);  // the chip keeps sampling, its values frozen
}

TEST(SensorFaults, ABiasStepAddsExactlyToTheExactReadings) {
  SimConfig c = rolling_config();
  ImuBiasStep bias{{0.01, -0.02, 0.03}, {0.5, 0.0, -0.25}};
  c.faults = {fault(bias, 0.2)};
  const SimModel m = make_model(c);
  SimData d(m);
  fly(m, d, uneven(c), 0.4, [&] {
    if (d.tick <= 200) return;
    // sense() at tick k - 1 read the state before that tick's step; the IMU reading is of then.
    const ImuReading& imu = d.sensors[0].imu;
    const SensorReadings& r = d.sensors[0];
    ASSERT_EQ(imu.gyro_B_rad_s, r.truth.state.w_B + bias.gyro_B_rad_s) << d.tick;
  });
}

SimConfig gps_config() {
  SimConfig c = rolling_config();
  vehicle(c).sensors.gps.latency_s = 0.0;
  return c;
}

TEST(SensorFaults, AGpsJumpMovesTheReportedPositionByTheJumpAndTheTruthNotAtAll) {
  SimConfig nominal = gps_config();
  SimConfig jumped = nominal;
  const Eigen::Vector3d offset(10.0, -4.0, 2.5);
  jumped.faults = {fault(GpsJump{offset}, 0.25, 0.65)};
  const SimModel m = make_model(jumped);
  SimData d(m);
  int fixes = 0;
  fly(m, d, uneven(jumped), 1.0, [&] {
    const GpsReading& fix = d.sensors[0].gps;
    const RigidBodyState& truth = d.sensors[0].truth.state;  // sampled at the same tick as the fix
    if (fix.t_s != d.sensors[0].truth.t_s) return;
    const bool active = fix.t_s >= 0.25 && fix.t_s < 0.65;
    ASSERT_EQ(fix.p_W_m, truth.p_W + (active ? offset : Eigen::Vector3d::Zero())) << "t = " << fix.t_s;
    ++fixes;
  });
  EXPECT_EQ(fixes, 10);
  // The physics never sees the receiver: the same bytes as without the fault.
  EXPECT_EQ(test::hash_log(run_for(nominal, uneven(nominal), 1.0).log),
            test::hash_log(run_for(jumped, uneven(jumped), 1.0).log));
}

TEST(SensorFaults, ALostFixReportsNoFixUntilTheFaultEnds) {
  SimConfig c = gps_config();
  c.faults = {fault(GpsLoss{}, 0.3, 0.6)};
  const SimModel m = make_model(c);
  SimData d(m);
  fly(m, d, uneven(c), 0.8, [&] {
    const GpsReading& fix = d.sensors[0].gps;
    const bool lost = fix.t_s >= 0.3 && fix.t_s < 0.6;
    ASSERT_EQ(fix.fix, lost ? GpsFix::none : GpsFix::fix_3d) << "t = " << fix.t_s;
    ASSERT_EQ(fix.satellites, lost ? 0 : 12);
  });
}

// Flies `c` with the uneven rotors and calls check(d) after each tick whose sensors
// sampled at or after from_s (the sample of the tick before); returns how many it checked.
template <class Check>
int checked_samples(const SimConfig& c, double from_s, double duration_s, Check&& check) {
  const SimModel m = make_model(c);
  SimData d(m);
  int n = 0;
  fly(m, d, uneven(c), duration_s, [&] {
    if (d.t_s - m.dt_s < from_s - 1e-12) return;
    check(d);
    ++n;
  });
  return n;
}

TEST(SensorFaults, AScaleErrorScalesAndASaturationClipsTheExactReadings) {
  SimConfig c = rolling_config();
  vehicle(c).initial.state.w_B.x() = 1.5;  // rolling fast enough to reach the cut range throughout
  c.faults = {fault(ImuScale{0.1, -0.05}, 0.1), fault(ImuSaturation{0.3, 0.0}, 0.1)};
  int clipped = 0;
  const int n = checked_samples(c, 0.1, 0.3, [&](const SimData& d) {
    const Eigen::Vector3d expected = (1.1 * d.sensors[0].truth.state.w_B).cwiseMax(-0.3).cwiseMin(0.3);
    ASSERT_EQ(d.sensors[0].imu.gyro_B_rad_s, expected);
    clipped += d.sensors[0].imu.gyro_B_rad_s.x() == 0.3 ? 1 : 0;
  });
  EXPECT_EQ(n, 200);
  EXPECT_GT(clipped, 100);  // clipped while 1.1 p > 0.3 rad/s (the rest checks the scale alone)
}

TEST(SensorFaults, AVibrationAddsItsSineFromTheFaultsStart) {
  SimConfig c = rolling_config();
  ImuVibration vibration{80.0, {0.0, 0.0, 3.0}, {0.02, 0.0, 0.0}};
  c.faults = {fault(vibration, 0.1)};
  SimConfig nominal = rolling_config();
  const test::Run without = run_for(nominal, uneven(nominal), 0.3);
  const SimModel m = make_model(c);
  SimData d(m);
  int n = 0;
  fly(m, d, uneven(c), 0.3, [&] {
    const double t_s = d.sensors[0].imu.t_s;
    if (t_s < 0.1 - 1e-12) return;
    const double s = std::sin(2.0 * std::numbers::pi * 80.0 * (t_s - 0.1));
    // The vibration is in what the chip reads: the flight (truth) is untouched.
    ASSERT_NEAR(d.sensors[0].imu.gyro_B_rad_s.x(), d.sensors[0].truth.state.w_B.x() + 0.02 * s, 1e-15);
    ++n;
  });
  EXPECT_EQ(n, 200);
  EXPECT_EQ(test::hash_log(without.log), test::hash_log(run_for(c, uneven(c), 0.3).log));
}

TEST(SensorFaults, AStuckBarometerHoldsAndADriftingOneRampsExactly) {
  SimConfig c = hover_config();
  vehicle(c).initial.state.v_W = {0.0, 0.0, 1.0};
  const RotorSpeedTable input = hover_input(c);
  SimConfig drift = c;
  c.faults = {fault(BaroStuck{}, 0.2)};
  drift.faults = {fault(BaroDrift{-12.0}, 0.2)};
  const SimModel stuck_model = make_model(c), drift_model = make_model(drift);
  SimData stuck(stuck_model), drifting(drift_model);
  double held_Pa = 0.0;
  int n = 0;
  for (int k = 0; k < 600; ++k) {
    step(stuck_model, stuck);
    step(drift_model, drifting);
    const BaroReading& b = stuck.sensors[0].baro;
    if (stuck.tick == 181) held_Pa = b.pressure_Pa;  // 50 Hz: sampled at 0.18 s, the last before 0.2 s
    if (b.t_s < 0.2 - 1e-9) continue;
    ASSERT_EQ(b.pressure_Pa, held_Pa);
    const BaroReading& r = drifting.sensors[0].baro;
    const double truth_Pa = isa_pressure_Pa(c.site.altitude_m + drifting.sensors[0].truth.state.p_W.z(),
                                            c.site.sea_level_pressure_Pa);
    if (r.t_s == drifting.sensors[0].truth.t_s) {
      ASSERT_NEAR(r.pressure_Pa - truth_Pa, -12.0 * (r.t_s - 0.2), 1e-9);
    }
    ++n;
  }
  EXPECT_GT(n, 300);
}

TEST(SensorFaults, MagneticInterferenceAddsItsField) {
  SimConfig c = rolling_config();
  c.faults = {fault(MagInterference{{5.0, -3.0, 20.0}}, 0.1)};
  SimConfig nominal = rolling_config();
  const SimModel m = make_model(c), m0 = make_model(nominal);
  SimData d(m), d0(m0);
  int n = 0;
  for (int k = 0; k < 300; ++k) {
    step(m, d);
    step(m0, d0);
    if (d.sensors[0].mag.t_s < 0.1 - 1e-9) continue;
    ASSERT_EQ(d.sensors[0].mag.field_B_uT, d0.sensors[0].mag.field_B_uT + Eigen::Vector3d(5.0, -3.0, 20.0));
    ++n;
  }
  EXPECT_EQ(n, 200);
}

TEST(SensorFaults, AGpsDriftWalksTheFixesAwayAtItsRateAndADegradedOneReportsFewerSatellites) {
  SimConfig c = gps_config();
  const Eigen::Vector3d rate(0.5, -0.25, 0.0);
  c.faults = {fault(GpsDrift{rate}, 0.2), fault(GpsDegraded{5, 4.0}, 0.5)};
  int fixes = 0;
  checked_samples(c, 0.0, 1.0, [&](const SimData& d) {
    const GpsReading& fix = d.sensors[0].gps;
    if (fix.t_s != d.sensors[0].truth.t_s) return;
    ++fixes;
    const RigidBodyState& truth = d.sensors[0].truth.state;
    const double since_s = std::max(0.0, fix.t_s - 0.2);
    ASSERT_NEAR((fix.p_W_m - truth.p_W - since_s * rate).norm(), 0.0, 1e-12) << fix.t_s;
    ASSERT_EQ(fix.v_W_m_s, truth.v_W + (fix.t_s >= 0.2 ? rate : Eigen::Vector3d::Zero()));
    ASSERT_EQ(fix.satellites, fix.t_s >= 0.5 ? 5 : 12);
    const double accuracy = std::hypot(0.5, 2.0) * (fix.t_s >= 0.5 ? 4.0 : 1.0);
    ASSERT_DOUBLE_EQ(fix.horizontal_accuracy_m, accuracy);
  });
  EXPECT_EQ(fixes, 10);
}

TEST(SensorFaults, ARangefinderDropsOutOrSticksAtItsMaximum) {
  SimConfig c = test::config_at({0.0, 0.0, 2.0});  // Bullet: the ground below
  const RotorSpeedTable input = hover_input(c);
  c.faults = {fault(RangefinderDropout{}, 0.1, 0.2), fault(RangefinderStuckMax{}, 0.3)};
  const SimModel m = make_model(c);
  SimData d(m);
  fly(m, d, input, 0.5, [&] {
    const RangeReading& r = d.sensors[0].range;
    if (r.t_s < 0.1) {
      ASSERT_TRUE(r.valid);
      ASSERT_NEAR(r.range_m, 2.0, 0.01);
    } else if (r.t_s < 0.2) {
      ASSERT_FALSE(r.valid);
    } else if (r.t_s >= 0.3) {
      ASSERT_TRUE(r.valid);
      ASSERT_EQ(r.range_m, vehicle(c).sensors.rangefinder.max_range_m);
    }
  });
}

// A 4S pack on an electric drive, hovering.
SimConfig battery_config() {
  SimConfig c = hover_config();
  AirframeParams& a = vehicle(c).airframe;
  a.motor.electric = MotorElectricParams{100.0, 0.1, 0.0, 14.8};
  a.battery = BatteryParams{};
  a.battery->cells = 4;
  return c;
}

TEST(PowerFaults, AFailedCellTakesItsOpenCircuitVoltageAndAddsItsResistance) {
  const BatteryParams pack = *battery_config().vehicles[0].airframe.battery;
  const std::vector<Fault> faults{fault(BatteryCellFailure{1, 0.02}, 1.0)};
  const std::vector<int> mine{0};
  std::vector<FaultState> states(1);
  EXPECT_FALSE(faulted_battery(pack, faults, mine, states));
  states[0].began_s = 1.0;
  const BatteryParams broken = *faulted_battery(pack, faults, mine, states);
  EXPECT_EQ(broken.cells, 3);
  EXPECT_EQ(broken.resistance_Ohm, pack.resistance_Ohm + 0.02);
  // n OCV(soc) with one cell fewer: three quarters of the pack's, at every charge.
  EXPECT_DOUBLE_EQ(open_circuit_voltage_V(broken, 0.6), 0.75 * open_circuit_voltage_V(pack, 0.6));
  // The cut-off stays the whole pack's: 4 x 3.0 V.
  EXPECT_DOUBLE_EQ(static_cast<double>(broken.cells) * broken.cutoff_cell_voltage_V, 12.0);
}

TEST(PowerFaults, ACapacityLossTakesItsShareOfTheChargeAsItBegins) {
  SimConfig c = battery_config();
  const RotorSpeedTable input = hover_input(c);
  c.faults = {fault(BatteryCapacityLoss{0.4}, 0.5)};
  const SimModel m = make_model(c);
  SimData d(m);
  double soc_before = 0.0, soc_after = 0.0, drawn_after = 0.0;
  fly(m, d, input, 0.503, [&] {
    if (d.tick == 500) soc_before = d.power[0].battery.soc;
    if (d.tick == 501) soc_after = d.power[0].battery.soc, drawn_after = soc_after;
    if (d.tick == 502) drawn_after -= d.power[0].battery.soc;
  });
  // The tick at 0.5 s keeps 60 % of the charge, then draws a tick's, as the next tick
  // draws at that lower charge (within 1 % of it).
  EXPECT_GT(drawn_after, 0.0);
  EXPECT_NEAR(soc_after, 0.6 * soc_before - drawn_after, 0.01 * drawn_after);
}

TEST(FaultTiming, AnAltitudeConditionStartsTheFaultAtTheFirstTickAboveIt) {
  SimConfig c = hover_config();
  vehicle(c).initial.state.v_W = {0.0, 0.0, 2.0};  // climbing through 10.5 m at about 0.25 s
  const RotorSpeedTable input = hover_input(c);
  Fault f = fault(ImuStuck{}, 0.0);
  f.timing.min_altitude_m = 10.5;
  c.faults = {f};
  const test::Run r = run_for(c, input, 1.0);
  ASSERT_TRUE(r.data.faults[0].began_s);
  const double began_s = *r.data.faults[0].began_s;
  for (const LogRow& row : r.log) {
    if (std::abs(row.t_s - began_s) < 1e-12) { EXPECT_GE(row.state.p_W.z(), 10.5); }
    if (std::abs(row.t_s - (began_s - 0.001)) < 1e-12) { EXPECT_LT(row.state.p_W.z(), 10.5); }
  }
}

TEST(FaultTiming, ADistanceConditionStartsTheFaultWhereFreeFallHasCoveredIt) {
  SimConfig c = hover_config();
  Fault f = fault(GpsLoss{}, 0.0);
  f.timing.min_distance_m = 1.0;
  c.faults = {f};
  vehicle(c).airframe.linear_drag_kg_s.setZero();
  const test::Run r = run_for(c, test::motors_off(), 1.0);
  // Free fall covers d = g t^2 / 2: 1 m at t = sqrt(2 / g) = 0.4515 s; the odometer sums
  // the chords between ticks, so it begins at the first tick at or after that.
  const double t_closed_s = std::sqrt(2.0 / test::gravity_m_s2(c));
  ASSERT_TRUE(r.data.faults[0].began_s);
  EXPECT_GE(*r.data.faults[0].began_s, t_closed_s - 0.001);
  EXPECT_LE(*r.data.faults[0].began_s, t_closed_s + 0.001);
}

TEST(FaultTiming, AFaultWhoseEndComesBeforeItsConditionNeverBegins) {
  SimConfig c = hover_config();
  Fault f = fault(RotorStop{1}, 0.0, 0.5);
  f.timing.min_altitude_m = 100.0;
  c.faults = {f};
  const test::Run r = run_for(c, hover_input(c), 1.0);
  EXPECT_FALSE(r.data.faults[0].began_s);
  EXPECT_FALSE(r.data.faults[0].ended_s);
}

TEST(FaultValidation, BadFaultsAreRefusedByName) {
  SimConfig c = hover_config();
  c.faults = {fault(RotorStop{5}, 1.0)};
  EXPECT_EQ(error_of(c), "faults[0].rotor must be a rotor of the vehicle's plus layout, 1..4 (got 5)");
  c.faults = {fault(RotorStop{1}, 2.0, 1.0)};
  EXPECT_EQ(error_of(c), "faults[0].end_s must be > at_s 2 (got 1)");
  c.faults = {fault(ImuStuck{}, 0.0)};
  c.faults[0].vehicle = 1;
  EXPECT_EQ(error_of(c), "faults[0].vehicle must be a vehicle index in [0, 1) (got 1)");
  c.faults.assign(kMaxFaults + 1, fault(ImuStuck{}, 0.0));
  EXPECT_EQ(error_of(c), "faults lists 65 faults; at most 64");
}

TEST(FaultLabels, SayWhatBroke) {
  EXPECT_EQ(fault_label(RotorStop{3}), "rotor 3 stopped");
  EXPECT_EQ(fault_label(RotorThrustLoss{2, 0.4}), "rotor 2 lost 40 % of its thrust");
  EXPECT_EQ(fault_label(GpsJump{{10.0, 0.0, -2.5}}), "GPS jump (10, 0, -2.5) m");
}

}  // namespace
}  // namespace quadsim
