// The analytic clearance geometry and the vehicle's bounding sphere.

#include <gtest/gtest.h>

#include <cmath>

#include "quadsim/world/geometry.hpp"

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
}  // namespace
}  // namespace quadsim
