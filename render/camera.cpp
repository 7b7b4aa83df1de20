#include "quadsim/render/camera.hpp"

#include <cmath>
#include <numbers>

namespace quadsim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

Eigen::Vector3d vehicle_or(const std::optional<Eigen::Vector3d>& point_W, const Eigen::Vector3d& p_W) {
  return point_W ? *point_W : p_W;
}

}  // namespace

double CameraIntrinsics::focal_px() const { return 0.5 * height_px / std::tan(0.5 * fov_y_deg * kDegToRad); }

CameraPose look_at(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W) {
  const Eigen::Vector3d forward_W = (target_W - eye_W).normalized();
  // Below ~0.6 deg from vertical, forward x z_W is too short to define "right" stably.
  const Eigen::Vector3d up_W =
      forward_W.cross(Eigen::Vector3d::UnitZ()).norm() > 1e-2 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d right_W = forward_W.cross(up_W).normalized();
  CameraPose pose;
  pose.p_WC = eye_W;
  pose.R_WC.col(0) = right_W;
  pose.R_WC.col(1) = forward_W.cross(right_W);  // image down
  pose.R_WC.col(2) = forward_W;
  return pose;
}

std::optional<Eigen::Vector2d> project_px(const CameraIntrinsics& intrinsics, const CameraPose& pose,
                                          const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p_C = pose.R_WC.transpose() * (p_W - pose.p_WC);
  if (p_C.z() <= 0.0) return std::nullopt;
  const double f_px = intrinsics.focal_px();
  return Eigen::Vector2d(0.5 * intrinsics.width_px + f_px * p_C.x() / p_C.z(),
                         0.5 * intrinsics.height_px + f_px * p_C.y() / p_C.z());
}

Eigen::Vector3d chase_target_eye_W(const ChaseRig& rig, const Eigen::Vector3d& p_W, const Eigen::Quaterniond& q_WB) {
  Eigen::Vector3d heading_W = q_WB * Eigen::Vector3d::UnitX();
  heading_W.z() = 0.0;
  // Nose pointing straight up or down has no heading; fall back to +x_W.
  heading_W = heading_W.norm() > 1e-6 ? heading_W.normalized() : Eigen::Vector3d::UnitX();
  return p_W - rig.distance_m * heading_W + rig.height_m * Eigen::Vector3d::UnitZ();
}

Eigen::Vector3d smooth_eye_W(const Eigen::Vector3d& previous_eye_W, const Eigen::Vector3d& target_eye_W, double dt_s,
                             double time_constant_s) {
  if (time_constant_s <= 0.0) return target_eye_W;
  const double blend = 1.0 - std::exp(-dt_s / time_constant_s);
  return previous_eye_W + blend * (target_eye_W - previous_eye_W);
}

CameraPose rig_pose(const CameraRig& rig, const Eigen::Vector3d& p_W, const Eigen::Quaterniond& q_WB, double t_s,
                    double dt_s, const std::optional<Eigen::Vector3d>& previous_eye_W) {
  struct Visitor {
    const Eigen::Vector3d& p_W;
    const Eigen::Quaterniond& q_WB;
    double t_s, dt_s;
    const std::optional<Eigen::Vector3d>& previous_eye_W;

    CameraPose operator()(const ChaseRig& r) const {
      const Eigen::Vector3d target_eye_W = chase_target_eye_W(r, p_W, q_WB);
      const Eigen::Vector3d eye_W =
          previous_eye_W ? smooth_eye_W(*previous_eye_W, target_eye_W, dt_s, r.time_constant_s) : target_eye_W;
      return look_at(eye_W, p_W);
    }
    CameraPose operator()(const LookAtRig& r) const { return look_at(r.eye_W, vehicle_or(r.target_W, p_W)); }
    CameraPose operator()(const OrbitRig& r) const {
      const Eigen::Vector3d centre_W = vehicle_or(r.centre_W, p_W);
      const double angle_rad = r.phase_rad + r.rate_rad_s * t_s;
      const Eigen::Vector3d eye_W =
          centre_W + Eigen::Vector3d(r.radius_m * std::cos(angle_rad), r.radius_m * std::sin(angle_rad), r.height_m);
      return look_at(eye_W, centre_W);
    }
    CameraPose operator()(const TopDownRig& r) const {
      return look_at(p_W + r.height_m * Eigen::Vector3d::UnitZ(), p_W);
    }
    CameraPose operator()(const OnboardRig& r) const {
      const double pitch_rad = r.pitch_down_deg * kDegToRad;
      const double c = std::cos(pitch_rad), s = std::sin(pitch_rad);
      Eigen::Matrix3d R_BC;
      R_BC.col(2) = Eigen::Vector3d(c, 0.0, -s);   // forward: x_B tilted down
      R_BC.col(1) = Eigen::Vector3d(-s, 0.0, -c);  // image down
      R_BC.col(0) = R_BC.col(1).cross(R_BC.col(2));
      const Eigen::Matrix3d R_WB = q_WB.toRotationMatrix();
      return CameraPose{p_W + R_WB * r.p_BC, R_WB * R_BC};
    }
  };
  return std::visit(Visitor{p_W, q_WB, t_s, dt_s, previous_eye_W}, rig);
}

CameraPose CameraDirector::next(const Eigen::Vector3d& p_W, const Eigen::Quaterniond& q_WB, double t_s) {
  if (t_s < last_t_s_) eye_W_.reset();  // a negative dt would run the lag backwards, away from the target
  const CameraPose pose = rig_pose(spec_.rig, p_W, q_WB, t_s, t_s - last_t_s_, eye_W_);
  eye_W_ = pose.p_WC;
  last_t_s_ = t_s;
  return pose;
}

}  // namespace quadsim
