// Hover with your own controller, MuJoCo style: each tick, sense(), read the sensors,
// write the command into the data, act(). No scenario file and no callbacks.
//
//   ./hover            flies 5 s from 0.3 m off the set point, prints the error each second,
//                      and exits 0 if it holds within 1 cm of the set point at the end.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <quadsim/engine/sim.hpp>

int main() {
  using namespace quadsim;

  SimConfig config;                               // the default world and airframe (docs/conventions.md)
  VehicleConfig& vehicle = config.vehicles.front();
  vehicle.initial.state.p_W = {0.3, -0.2, 1.0};  // start off the set point
  vehicle.sensors.noise = true;                   // noisy pose sensor and IMU, seeded
  vehicle.measurement = MeasurementSource::sensors;
  vehicle.initial.rotor_speeds_rad_s.setConstant(hover_rotor_speed_rad_s(vehicle.airframe, 9.81));

  const SimModel model = make_model(config);  // validated once, meshes loaded once
  SimData data(model);
  const AirframeParams& a = vehicle.airframe;
  const Eigen::Vector3d target_W(0.0, 0.0, 1.5);  // [m]

  for (int tick = 0; data.t_s < 5.0; ++tick) {
    sense(model, data);
    const FlightMeasurement m = measurement(model, data, 0);  // what the sensors say
    // A small cascade: position error -> tilt set point (E11: phi_d = -u_y at psi = 0),
    // altitude error -> thrust with gravity feed-forward, attitude -> torques.
    const Eigen::Vector3d e_W = target_W - m.p_W;
    const double theta_d = std::clamp(0.5 * e_W.x() - 0.5 * m.v_W.x(), -0.3, 0.3);
    const double phi_d = std::clamp(-(0.5 * e_W.y() - 0.5 * m.v_W.y()), -0.3, 0.3);
    const double thrust_N = a.mass_kg * (9.81 + 4.0 * e_W.z() - 3.0 * m.v_W.z()) /
                            (std::cos(m.eta.x()) * std::cos(m.eta.y()));
    const Eigen::Vector3d eta_error(phi_d - m.eta.x(), theta_d - m.eta.y(), -m.eta.z());
    const Eigen::Vector3d tau_B = a.inertia_kg_m2.cwiseProduct(100.0 * eta_error - 20.0 * m.w_B);
    data.U[0] = ControlInput(thrust_N, tau_B.x(), tau_B.y(), tau_B.z());  // [N, N m, N m, N m]
    data.command[0] = CommandKind::control_input;                         // act() mixes U into rotor speeds
    act(model, data);
    if (tick % 1000 == 0) {
      std::printf("t = %.1f s  p_W = (%+.3f, %+.3f, %.3f) m\n", data.t_s, data.state[0].p_W.x(), data.state[0].p_W.y(),
                  data.state[0].p_W.z());
    }
  }
  const double error_m = (data.state[0].p_W - target_W).norm();
  std::printf("after %.1f s: %.4f m from the set point\n", data.t_s, error_m);
  return error_m < 0.01 ? 0 : 1;
}
