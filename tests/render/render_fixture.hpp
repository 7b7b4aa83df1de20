#pragma once
// Shared set-up for the pixel tests: the real vehicle mesh at a known pose, seen by a
// fixed camera at a small resolution (llvmpipe on two cores).

#include <Eigen/Geometry>
#include <memory>

#include "quadsim/render/camera.hpp"
#include "quadsim/render/renderer.hpp"

namespace quadsim::test {

inline const CameraIntrinsics kSmallCamera{160, 120, 50.0, 0.02, 400.0};

inline SceneSnapshot vehicle_at_known_pose() {
  SceneSnapshot snapshot;
  snapshot.t_s = 2.5;
  snapshot.focused().p_W = {0.3, 0.2, 1.0};
  snapshot.focused().q_WB = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX());
  snapshot.focused().rotor_angle_rad = {0.2, 0.7, 1.3, 2.9};
  snapshot.hud.enabled = false;
  return snapshot;
}

// About 55 degrees down onto the vehicle, so that hub and rotors do not hide each other.
inline CameraPose overhead_camera() { return look_at({-0.5, -0.3, 2.3}, {0.3, 0.2, 1.0}); }
// About 15 degrees down: sky in the top rows, ground in the bottom rows.
inline CameraPose horizon_camera() { return look_at({-1.2, -0.6, 1.45}, {0.3, 0.2, 1.0}); }

// One renderer for the whole test binary: context and mesh upload happen once.
inline Renderer& shared_renderer() {
  static Renderer renderer(default_scene());
  return renderer;
}

}  // namespace quadsim::test
