#include <gtest/gtest.h>

#include "quadsim/render/camera.hpp"

namespace quadsim {
namespace {

const CameraIntrinsics kIntrinsics{320, 240, 60.0, 0.02, 400.0};

void expect_rotation(const Eigen::Matrix3d& R) {
  EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
}

TEST(Camera, LookAtPutsTheTargetAtTheImageCentreWithWorldUpUp) {
  const CameraPose pose = look_at({-3.0, 1.0, 2.0}, {1.0, 2.0, 0.5});
  expect_rotation(pose.R_WC);
  const Eigen::Vector2d centre = *project_px(kIntrinsics, pose, {1.0, 2.0, 0.5});
  EXPECT_NEAR(centre.x(), 160.0, 1e-9);
  EXPECT_NEAR(centre.y(), 120.0, 1e-9);
  // A point above the target appears higher in the image (smaller v).
  EXPECT_LT(project_px(kIntrinsics, pose, {1.0, 2.0, 1.5})->y(), 120.0);
}

TEST(Camera, PinholeFocalLengthFollowsTheVerticalFieldOfView) {
  const CameraPose pose = look_at(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
  // A point on the upper edge of the field of view projects to v = 0.
  const double half_fov = 30.0 * M_PI / 180.0;
  const Eigen::Vector2d edge = *project_px(kIntrinsics, pose, {1.0, 0.0, std::tan(half_fov)});
  EXPECT_NEAR(edge.y(), 0.0, 1e-9);
  EXPECT_FALSE(project_px(kIntrinsics, pose, {-1.0, 0.0, 0.0}).has_value());
}

TEST(Camera, ChaseSmoothingIsAnExactFirstOrderLag) {
  const Eigen::Vector3d from{0.0, 0.0, 0.0}, to{1.0, 2.0, 3.0};
  const Eigen::Vector3d one_step = smooth_eye_W(from, to, 0.2, 0.35);
  const Eigen::Vector3d two_steps = smooth_eye_W(smooth_eye_W(from, to, 0.1, 0.35), to, 0.1, 0.35);
  EXPECT_LT((one_step - two_steps).norm(), 1e-12);
  EXPECT_LT((one_step - (1.0 - std::exp(-0.2 / 0.35)) * to).norm(), 1e-12);
  EXPECT_EQ(smooth_eye_W(from, to, 0.1, 0.0), to);
}

TEST(Camera, ChaseSitsBehindAndAboveAlongTheHeadingAndSnapsOnTheFirstFrame) {
  const ChaseRig rig{2.0, 1.0, 0.5};
  const Eigen::Vector3d p_W{1.0, 1.0, 1.0};
  // Yawed to +y and rolled: the camera follows the yaw only.
  const Eigen::Quaterniond q_WB =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX());
  EXPECT_LT((chase_target_eye_W(rig, p_W, q_WB) - Eigen::Vector3d(1.0, -1.0, 2.0)).norm(), 1e-12);
  CameraDirector director(CameraSpec{kIntrinsics, rig});
  EXPECT_LT((director.next(p_W, q_WB, 0.0).p_WC - Eigen::Vector3d(1.0, -1.0, 2.0)).norm(), 1e-12);
  // The vehicle jumps; the eye lags behind but the vehicle stays centred.
  const Eigen::Vector3d jumped_W{3.0, 1.0, 1.0};
  const CameraPose pose = director.next(jumped_W, q_WB, 0.1);
  EXPECT_GT((pose.p_WC - chase_target_eye_W(rig, jumped_W, q_WB)).norm(), 0.5);
  EXPECT_NEAR(project_px(kIntrinsics, pose, jumped_W)->x(), 160.0, 1e-9);
  // The world reset (time back to 0): the eye snaps to the target again.
  EXPECT_LT((director.next(jumped_W, q_WB, 0.0).p_WC - chase_target_eye_W(rig, jumped_W, q_WB)).norm(), 1e-12);
}

TEST(Camera, OrbitIsAFunctionOfSimTime) {
  const OrbitRig rig{Eigen::Vector3d::Zero(), 4.0, 2.0, 0.5, 0.0};
  const CameraPose at_zero = rig_pose(rig, Eigen::Vector3d::Ones(), Eigen::Quaterniond::Identity(), 0.0, 0.0, {});
  EXPECT_LT((at_zero.p_WC - Eigen::Vector3d(4.0, 0.0, 2.0)).norm(), 1e-12);
  const CameraPose quarter = rig_pose(rig, Eigen::Vector3d::Ones(), Eigen::Quaterniond::Identity(), M_PI, 0.0, {});
  EXPECT_LT((quarter.p_WC - Eigen::Vector3d(0.0, 4.0, 2.0)).norm(), 1e-12);
}

TEST(Camera, TopDownHasPlusXRightAndPlusYUp) {
  const Eigen::Vector3d p_W{2.0, 3.0, 1.0};
  const CameraPose pose = rig_pose(TopDownRig{6.0}, p_W, Eigen::Quaterniond::Identity(), 0.0, 0.0, {});
  expect_rotation(pose.R_WC);
  const Eigen::Vector2d centre = *project_px(kIntrinsics, pose, p_W);
  EXPECT_GT(project_px(kIntrinsics, pose, p_W + Eigen::Vector3d::UnitX())->x(), centre.x() + 10.0);
  EXPECT_LT(project_px(kIntrinsics, pose, p_W + Eigen::Vector3d::UnitY())->y(), centre.y() - 10.0);
}

TEST(Camera, OnboardLooksAlongBodyXAndTurnsWithTheBody) {
  const OnboardRig rig{Eigen::Vector3d(0.1, 0.0, 0.0), 0.0};
  const Eigen::Quaterniond q_WB(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  const CameraPose pose = rig_pose(rig, Eigen::Vector3d::Zero(), q_WB, 0.0, 0.0, {});
  expect_rotation(pose.R_WC);
  EXPECT_LT((pose.p_WC - Eigen::Vector3d(0.0, 0.1, 0.0)).norm(), 1e-12);
  EXPECT_LT((pose.R_WC.col(2) - Eigen::Vector3d::UnitY()).norm(), 1e-12);  // forward = x_B = +y_W
  EXPECT_LT((pose.R_WC.col(1) + Eigen::Vector3d::UnitZ()).norm(), 1e-12);  // image down = -z_W
}

}  // namespace
}  // namespace quadsim
