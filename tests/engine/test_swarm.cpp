// Several vehicles in one world: one id space, contacts between vehicles that name both
// vehicles and parts, a head-on strike at the closed-form time, rangefinders that see the
// other vehicles (never their own), the wake felt below another vehicle, far vehicles
// that change nothing, and vehicles that may not start inside each other.

#include <gtest/gtest.h>

#include <cmath>

#include "engine_test_util.hpp"

namespace quadsim {
namespace {

VehicleConfig named(const std::string& name, const Eigen::Vector3d& p_W) {
  VehicleConfig v;
  v.name = name;
  v.initial.state.p_W = p_W;
  return v;
}

// Every vehicle at hover speed, ideal motors, commanded to stay there.
void hover_all(SimConfig& c) {
  for (VehicleConfig& v : c.vehicles) {
    v.airframe.motor.time_constant_s = 0.0;
    v.initial.rotor_speeds_rad_s = RotorVector::Constant(hover_rotor_speed_rad_s(v.airframe, -c.world.g_W_m_s2.z()));
  }
}

// The largest x of the mesh's points: how far the vehicle reaches ahead of its centre [m].
double reach_x_m(const SimModel& m, int v) {
  double reach = -1e9;
  for (const MeshPart& part : m.vehicles[static_cast<std::size_t>(v)].mesh->parts) {
    for (const Eigen::Vector3f& p : part.positions_m) reach = std::max(reach, static_cast<double>(p.x()));
  }
  return reach;
}

TEST(Swarm, OneIdSpaceForGroundObstaclesAndVehicles) {
  SimConfig c;
  c.vehicles = {named("a", {0, 0, 1}), named("b", {3, 0, 1})};
  Obstacle wall;
  wall.name = "wall";
  wall.p_W_m = {10, 0, 1};
  c.world.obstacles.push_back(wall);
  const SimModel m = make_model(c);
  EXPECT_EQ(m.body_count(), 4);
  EXPECT_EQ(m.body_name(0), "ground");
  EXPECT_EQ(m.body_name(1), "wall");
  EXPECT_EQ(m.body_name(m.vehicle_body_id(1)), "b");
  EXPECT_EQ(m.vehicle_of_body(m.vehicle_body_id(1)), 1);
  EXPECT_EQ(m.vehicle_of_body(1), -1);
}

TEST(Swarm, HeadOnStrikeAtTheClosedFormTimeNamingBothVehiclesAndParts) {
  // Level, at hover thrust, flying at each other along x at v0: only the linear drag acts
  // along x, so x(t) = x0 + v0 (m / D) (1 - exp(-D t / m)) for each. They touch when the
  // gap between their hulls (each reaching `reach` ahead, inflated by its margin) closes.
  SimConfig c;
  const double v0 = 2.0, x0 = 1.5;
  c.vehicles = {named("a", {-x0, 0, 2}), named("b", {x0, 0, 2})};
  c.vehicles[0].initial.state.v_W = {v0, 0, 0};
  c.vehicles[1].initial.state.v_W = {-v0, 0, 0};
  hover_all(c);
  const SimModel m = make_model(c);
  SimData d(m);
  test::ContactHistory contacts;
  attach(m, d, contacts);
  while (contacts.events.empty() && d.t_s < 2.0) step(m, d);
  ASSERT_FALSE(contacts.events.empty()) << "no contact";

  const AirframeParams& a = c.vehicles[0].airframe;
  const double margin_m = c.vehicles[0].vehicle.collision_margin_m;
  const double gap0_m = 2.0 * x0 - 2.0 * (reach_x_m(m, 0) + margin_m);  // a's rotor_1 to b's rotor_3
  const double tau_s = a.mass_kg / a.linear_drag_kg_s.x();
  const double t_contact_s = -tau_s * std::log(1.0 - gap0_m / (2.0 * v0 * tau_s));
  const ContactEvent& e = contacts.events.front();
  EXPECT_NEAR(e.t_s, t_contact_s, 2.0 * m.dt_s) << "closed form " << t_contact_s << " s";
  EXPECT_EQ(e.phase, ContactPhase::begin);
  EXPECT_EQ(e.vehicle, 0);
  EXPECT_EQ(e.other, "b");
  EXPECT_EQ(e.other_vehicle, 1);
  EXPECT_EQ(e.part, "rotor_1");
  EXPECT_EQ(e.other_part, "rotor_3");
  EXPECT_NEAR(e.relative_speed_m_s, 2.0 * v0 * std::exp(-t_contact_s / tau_s), 0.05) << "both move";
  std::printf("head-on: contact at %.4f s, closed form %.4f s (dt %.4f s)\n", e.t_s, t_contact_s, m.dt_s);
}

TEST(Swarm, ARangefinderSeesTheVehicleBelowNeverItsOwnBody) {
  SimConfig c;
  c.vehicles = {named("upper", {0.02, 0.01, 3.0}), named("lower", {0.0, 0.0, 1.5})};
  const SimModel m = make_model(c);
  SimData d(m);
  sense(m, d);
  // The lower vehicle's top under the ray: the highest of its triangles over (x, y).
  const Eigen::Vector2d xy(0.02, 0.01);
  double top_z = -1e9;
  for (const MeshPart& part : m.vehicles[1].mesh->parts) {
    for (std::size_t i = 0; i + 2 < part.indices.size(); i += 3) {
      const Eigen::Vector3d p0 = part.positions_m[part.indices[i]].cast<double>();
      const Eigen::Vector3d p1 = part.positions_m[part.indices[i + 1]].cast<double>();
      const Eigen::Vector3d p2 = part.positions_m[part.indices[i + 2]].cast<double>();
      const Eigen::Vector3d n = (p1 - p0).cross(p2 - p0);
      if (std::abs(n.z()) < 1e-12) continue;
      // Barycentric test of (x, y) in the triangle's projection, then its height there.
      const auto edge = [&](const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
        return (v.x() - u.x()) * (xy.y() - u.y()) - (v.y() - u.y()) * (xy.x() - u.x());
      };
      const double e0 = edge(p0, p1), e1 = edge(p1, p2), e2 = edge(p2, p0);
      if (!((e0 >= 0 && e1 >= 0 && e2 >= 0) || (e0 <= 0 && e1 <= 0 && e2 <= 0))) continue;
      top_z = std::max(top_z, p0.z() - (n.x() * (xy.x() - p0.x()) + n.y() * (xy.y() - p0.y())) / n.z());
    }
  }
  ASSERT_TRUE(d.sensors[0].range.valid);
  EXPECT_NEAR(d.sensors[0].range.range_m, 3.0 - (1.5 + top_z), 1e-4) << "upper reads lower's top, not its hull margin";
  std::printf("rangefinder over a vehicle: %.6f m, its top %.6f m below\n", d.sensors[0].range.range_m,
              3.0 - (1.5 + top_z));
  ASSERT_TRUE(d.sensors[1].range.valid);
  EXPECT_NEAR(d.sensors[1].range.range_m, 1.5, 1e-3) << "lower reads the ground, not itself";
}

// Vehicle 0's logged rows over 2 s, hovering with noisy sensors, the others anywhere.
std::vector<LogRow> first_vehicle_log(const SimConfig& c) {
  const SimModel m = make_model(c);
  SimData d(m);
  RowBuffer rows;
  Recorder recorder(1, {&rows});
  attach(m, d, recorder);
  std::vector<InputSource> inputs;
  for (const VehicleConfig& v : c.vehicles) inputs.emplace_back(RotorSpeedTable({{0.0, v.initial.rotor_speeds_rad_s}}));
  run(m, d, inputs, {.duration_s = 2.0});
  const std::span<const LogRow> log = rows.rows(0);
  return {log.begin(), log.end()};
}

TEST(Swarm, FarVehiclesChangeNothing) {
  SimConfig alone;
  alone.vehicles = {named("a", {0, 0, 2})};
  alone.vehicles[0].sensors.noise = true;
  alone.vehicles[0].initial.state.v_W = {0.3, -0.2, 0.1};
  hover_all(alone);
  SimConfig crowd = alone;
  for (int i = 1; i < 10; ++i) {
    crowd.vehicles.push_back(named("far" + std::to_string(i), {100.0 + 3.0 * i, 50.0, 2.0 + 0.5 * i}));
    crowd.vehicles.back().sensors.noise = true;
  }
  hover_all(crowd);
  const std::vector<LogRow> a = first_vehicle_log(alone), b = first_vehicle_log(crowd);
  EXPECT_EQ(test::hash_log(a), test::hash_log(b)) << "bit for bit, sensors included";
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.back().state.p_W, b.back().state.p_W);
}

TEST(Swarm, AVehicleBelowAnotherSinksInItsWakeAndOnlyThen) {
  // Two hovering vehicles, one 1.5 m below the other: with the downwash the lower one
  // feels the wake as a downward wind through its drag; the upper one feels nothing.
  SimConfig c;
  c.vehicles = {named("upper", {0, 0, 3.0}), named("lower", {0, 0, 1.5})};
  hover_all(c);
  const SimModel m = make_model(c);
  SimData d(m);
  step(m, d);
  EXPECT_EQ(d.wind_W_m_s[0], Eigen::Vector3d::Zero()) << "nothing above the source";
  EXPECT_LT(d.wind_W_m_s[1].z(), -1.0) << "m/s, downward";
  EXPECT_EQ(d.wind_W_m_s[1].head<2>(), Eigen::Vector2d::Zero());
  for (int i = 0; i < 499; ++i) step(m, d);
  EXPECT_LT(d.state[1].v_W.z(), -0.1) << "the lower one sinks";
  EXPECT_NEAR(d.state[0].v_W.z(), 0.0, 1e-9) << "the upper one does not";

  c.downwash.enabled = false;
  const SimModel still = make_model(c);
  SimData s(still);
  for (int i = 0; i < 500; ++i) step(still, s);
  EXPECT_EQ(s.wind_W_m_s[1], Eigen::Vector3d::Zero());
  EXPECT_NEAR(s.state[1].v_W.z(), 0.0, 1e-9);
}

TEST(Swarm, TheWakeRunsAreBitIdentical) {
  SimConfig c;
  c.vehicles = {named("upper", {0.1, 0, 3.0}), named("lower", {0, 0, 1.5}), named("side", {0.8, 0.6, 2.0})};
  for (VehicleConfig& v : c.vehicles) v.sensors.noise = true;
  hover_all(c);
  EXPECT_EQ(test::hash_log(first_vehicle_log(c)), test::hash_log(first_vehicle_log(c)));
}

TEST(Swarm, VehiclesMayNotStartInsideEachOtherOrShareAName) {
  SimConfig c;
  c.vehicles = {named("a", {0, 0, 1}), named("b", {0.5, 0, 1})};  // rotor discs 0.69 m across
  EXPECT_EQ(test::error_of(c),
            "vehicles[1].initial.p_W_m starts inside vehicle \"a\" (their collision shapes overlap)");
  c.vehicles[1].initial.state.p_W = {0.8, 0, 1};
  EXPECT_EQ(test::error_of(c), "");
  c.backend = Backend::analytical;
  c.vehicles[1].initial.state.p_W = {0.5, 0, 1};
  EXPECT_EQ(test::error_of(c), "vehicles[1].initial.p_W_m starts inside vehicle \"a\" (their collision shapes overlap)")
      << "either backend";
  c.vehicles[1] = named("a", {5, 0, 1});
  EXPECT_EQ(test::error_of(c), "vehicles[1].name \"a\" is not unique");
  c.vehicles[1].name = "ground";
  EXPECT_EQ(test::error_of(c), "vehicles[1].name \"ground\" already names the ground");
  SimConfig lone;
  Obstacle crate;
  crate.name = lone.vehicles[0].name;  // "vehicle", the default
  crate.p_W_m = {5, 0, 1};
  lone.world.obstacles.push_back(crate);
  EXPECT_EQ(test::error_of(lone), "") << "a lone vehicle's name names nothing in any output";
}

}  // namespace
}  // namespace quadsim
