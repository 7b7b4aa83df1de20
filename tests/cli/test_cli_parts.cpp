// Unit tests of the pieces behind the quadsim binary that its end-to-end tests cannot
// pin down exactly: the analytic clearance geometry, the vehicle radius, the JSON
// writer, and the loader's reading of a full scenario.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "apps/expectations.hpp"
#include "apps/json_writer.hpp"
#include "engine/scenario.hpp"

namespace quadsim {
namespace {

constexpr double kTol = 1e-12;

Obstacle at(ObstacleShape shape, const Eigen::Vector3d& p_W_m = Eigen::Vector3d::Zero(),
            const Eigen::Quaterniond& q_WO = Eigen::Quaterniond::Identity()) {
  return {.name = std::string("o"), .shape = std::move(shape), .p_W_m = p_W_m, .q_WO = q_WO, .material = {}};
}

TEST(Clearance, BoxFaceEdgeAndInside) {
  const Obstacle box = at(BoxShape{{1.0, 2.0, 3.0}}, {10.0, 0.0, 0.0});
  EXPECT_NEAR(distance_to_obstacle_m(box, {12.5, 0.0, 0.0}), 1.5, kTol);                   // off the +x face
  EXPECT_NEAR(distance_to_obstacle_m(box, {14.0, 5.0, 0.0}), std::hypot(3.0, 3.0), kTol);  // off an edge
  EXPECT_NEAR(distance_to_obstacle_m(box, {10.5, 0.0, 0.0}), -0.5, kTol);  // inside: to the nearest face
}

TEST(Clearance, RotatedBoxUsesItsFrame) {
  // Yawed 90 degrees: the long (2 m) half extent now lies along x_W.
  const Eigen::Quaterniond yaw(Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitZ()));
  const Obstacle box = at(BoxShape{{1.0, 2.0, 3.0}}, Eigen::Vector3d::Zero(), yaw);
  EXPECT_NEAR(distance_to_obstacle_m(box, {3.0, 0.0, 0.0}), 1.0, 1e-9);
  EXPECT_NEAR(distance_to_obstacle_m(box, {0.0, 3.0, 0.0}), 2.0, 1e-9);
}

TEST(Clearance, SphereCylinderCapsule) {
  EXPECT_NEAR(distance_to_obstacle_m(at(SphereShape{0.5}), {0.0, 3.0, 4.0}), 4.5, kTol);
  const Obstacle cylinder = at(CylinderShape{0.5, 1.0});
  EXPECT_NEAR(distance_to_obstacle_m(cylinder, {2.0, 0.0, 0.5}), 1.5, kTol);  // side
  EXPECT_NEAR(distance_to_obstacle_m(cylinder, {0.0, 0.2, 3.0}), 2.0, kTol);  // cap
  EXPECT_NEAR(distance_to_obstacle_m(cylinder, {3.5, 0.0, 5.0}), 5.0, kTol);  // rim: 3-4-5
  const Obstacle capsule = at(CapsuleShape{0.25, 1.0});
  EXPECT_NEAR(distance_to_obstacle_m(capsule, {1.0, 0.0, 0.3}), 0.75, kTol);  // side
  EXPECT_NEAR(distance_to_obstacle_m(capsule, {0.0, 0.0, 3.0}), 1.75, kTol);  // beyond a cap
}

TEST(Clearance, MeshObstaclesHaveNoAnalyticDistance) {
  EXPECT_THROW(distance_to_obstacle_m(at(MeshShape{}), Eigen::Vector3d::Zero()), std::invalid_argument);
}

TEST(Clearance, VehicleRadiusIsTheRotorTip) {
  // The rotor 1 disc's vertex on the +x axis: l + 0.12 m out, 0.038 m up (assets/meshes/README.md).
  const double radius_m = bounding_radius_m(load_mesh(VehicleDesc{}.mesh_file));
  EXPECT_NEAR(radius_m, std::hypot(0.225 + 0.12, 0.038), 1e-6);
}

TEST(JsonWriter, NestsEscapesAndWritesNonFiniteAsNull) {
  std::ostringstream out;
  JsonWriter j(out);
  j.begin_object().member("a", 1.5).member("s", "q\"\n").key("v").begin_array().value(true).end_array();
  j.member("inf", std::numeric_limits<double>::infinity()).key("empty").begin_array().end_array().end_object();
  EXPECT_EQ(out.str(),
            "{\n  \"a\": 1.5,\n  \"s\": \"q\\\"\\n\",\n  \"v\": [\n    true\n  ],\n  \"inf\": null,\n"
            "  \"empty\": []\n}\n");
}

TEST(Loader, ReadsAShippedScenario) {
  const Scenario s = load_scenario(asset_path("scenarios/collision/pole.yaml"));
  EXPECT_EQ(s.name, "pole");
  EXPECT_EQ(s.duration_s, 5.0);
  ASSERT_EQ(s.sim.world.obstacles.size(), 1u);
  const Obstacle& pole = s.sim.world.obstacles[0];
  const auto* cylinder = std::get_if<CylinderShape>(&pole.shape);
  ASSERT_NE(cylinder, nullptr);
  EXPECT_EQ(cylinder->radius_m, 0.02);
  EXPECT_EQ(pole.p_W_m, Eigen::Vector3d(1.5, 0.3, 1.5));
  EXPECT_EQ(s.controller.kind, ControllerKind::pd);
  ASSERT_TRUE(std::holds_alternative<WaypointReference>(s.reference));
  EXPECT_EQ(std::get<WaypointReference>(s.reference).waypoints.size(), 2u);
  ASSERT_EQ(s.expectations.size(), 1u);
  EXPECT_EQ(std::get<CollidesWith>(s.expectations[0].kind).part, "rotor_4");
  // Rotors start at hover speed unless the file says otherwise.
  EXPECT_NEAR(s.sim.initial.w_rad_s[0], hover_rotor_speed_rad_s(s.sim.airframe, 9.81), 1e-9);
}

TEST(Loader, DefaultReferenceHoldsTheInitialPose) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("quadsim_hold_" + std::to_string(getpid()) + ".yaml");
  std::ofstream(file) << "initial: {p_W_m: [1, 2, 3], euler_deg: [0, 0, 90]}\n";
  const Scenario s = load_scenario(file);
  const Reference r = reference_at(s.reference, 5.0);
  EXPECT_EQ(r.p_W, Eigen::Vector3d(1, 2, 3));
  EXPECT_NEAR(r.psi_rad, M_PI / 2.0, 1e-12);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace quadsim
