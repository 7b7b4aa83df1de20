#pragma once
// Pinhole cameras and the five rigs that place them: chase, fixed look-at, orbit,
// top-down and onboard. Camera frame C follows the computer-vision convention:
// x right, y down, z forward along the optical axis, so pixel coordinates come straight
// from the pinhole model.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <variant>

namespace quadsim {

struct CameraIntrinsics {
  int width_px = 640;
  int height_px = 480;
  double fov_y_deg = 60.0;  // full vertical field of view [deg]
  double near_m = 0.02;     // near clip distance [m]
  double far_m = 400.0;     // far clip distance [m]

  // Focal length in pixels (square pixels, so fx = fy).
  double focal_px() const;
};

struct CameraPose {
  Eigen::Vector3d p_WC = Eigen::Vector3d::Zero();      // camera centre in W [m]
  Eigen::Matrix3d R_WC = Eigen::Matrix3d::Identity();  // columns: x right, y down, z forward, in W
};

// A camera at eye_W looking at target_W, with world +z up in the image. When the view is
// (nearly) vertical the image "up" falls back to world +y.
CameraPose look_at(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W);

// Pixel coordinates (u right, v down; the centre of pixel (i, j) is (i + 0.5, j + 0.5))
// of a world point, or nothing if it lies behind the camera.
std::optional<Eigen::Vector2d> project_px(const CameraIntrinsics& intrinsics, const CameraPose& pose,
                                          const Eigen::Vector3d& p_W);

// --- Rigs --------------------------------------------------------------------------

// Behind and above the vehicle along its heading (yaw only, so rolling and pitching do
// not swing the camera), with the eye smoothed by a first-order lag.
struct ChaseRig {
  double distance_m = 2.2;        // horizontal distance behind the vehicle [m]
  double height_m = 0.9;          // height above the vehicle [m]
  double time_constant_s = 0.35;  // lag of the eye position; 0 means rigid [s]
};

struct LookAtRig {
  Eigen::Vector3d eye_W{-4.0, -4.0, 2.5};   // [m]
  std::optional<Eigen::Vector3d> target_W;  // empty: look at the vehicle [m]
};

// Circles a centre at a constant rate; the angle is a function of sim time only.
struct OrbitRig {
  std::optional<Eigen::Vector3d> centre_W;  // empty: orbit the vehicle [m]
  double radius_m = 4.0;                    // [m]
  double height_m = 2.0;                    // above the centre [m]
  double rate_rad_s = 0.3;                  // positive is counter-clockwise seen from above [rad/s]
  double phase_rad = -1.5707963267948966;   // angle at t = 0, from +x_W (default: on -y looking +y) [rad]
};

// Straight down from above the vehicle; image right is +x_W, image up is +y_W.
struct TopDownRig {
  double height_m = 8.0;  // above the vehicle [m]
};

// Rigidly attached to the body, looking along +x_B, optionally pitched down.
struct OnboardRig {
  Eigen::Vector3d p_BC{0.06, 0.0, -0.035};  // camera centre in B: under the hub front [m]
  double pitch_down_deg = 12.0;             // tilt of the optical axis below x_B [deg]
};

using CameraRig = std::variant<ChaseRig, LookAtRig, OrbitRig, TopDownRig, OnboardRig>;

struct CameraSpec {
  CameraIntrinsics intrinsics;
  CameraRig rig = ChaseRig{};
  bool hud = true;  // draw the HUD; false for a sensor's image (a policy's or a controller's input)
};

// Where the chase rig wants its eye for a vehicle at p_W with attitude q_WB.
Eigen::Vector3d chase_target_eye_W(const ChaseRig& rig, const Eigen::Vector3d& p_W, const Eigen::Quaterniond& q_WB);

// One smoothing step: a pure function of the previous eye, the target eye and dt. Exact
// discretisation of the first-order lag, so the result does not depend on how dt is split.
Eigen::Vector3d smooth_eye_W(const Eigen::Vector3d& previous_eye_W, const Eigen::Vector3d& target_eye_W, double dt_s,
                             double time_constant_s);

// Pose of a rig for vehicle state (p_W, q_WB) at sim time t_s. previous_eye_W is the
// chase rig's last eye (empty on the first frame: it snaps to the target); other rigs
// ignore it and dt_s.
CameraPose rig_pose(const CameraRig& rig, const Eigen::Vector3d& p_W, const Eigen::Quaterniond& q_WB, double t_s,
                    double dt_s, const std::optional<Eigen::Vector3d>& previous_eye_W);

// Keeps the one piece of camera state (the smoothed eye) between frames.
class CameraDirector {
 public:
  explicit CameraDirector(CameraSpec spec) : spec_(std::move(spec)) {}

  // Pose for the next frame at sim time t_s; dt is measured from the previous call. A time
  // earlier than the previous call's (the world was reset) snaps, as the first frame does.
  CameraPose next(const Eigen::Vector3d& p_W, const Eigen::Quaterniond& q_WB, double t_s);
  const CameraSpec& spec() const { return spec_; }

 private:
  CameraSpec spec_;
  std::optional<Eigen::Vector3d> eye_W_;
  double last_t_s_ = 0.0;
};

}  // namespace quadsim
