#pragma once
// What the renderer draws, as plain data. SceneDescription is static (built once);
// SceneSnapshot is the per-frame state sampled from the simulation. The renderer never
// steps physics: the caller adapts engine state into a snapshot.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "quadsim/world/mesh.hpp"
#include "quadsim/world/scene.hpp"

namespace quadsim {

// An obstacle as the world describes it (world/scene.hpp: shape, pose, name), with the
// colour it is drawn in. Primitives take the colour; meshes keep their own materials.
struct SceneObstacle {
  Obstacle obstacle;
  Eigen::Vector3f rgb{0.62f, 0.58f, 0.52f};  // linear RGB in [0, 1]
};

// An unrotated obstacle at p_W_m, drawn in rgb.
SceneObstacle scene_obstacle(std::string name, ObstacleShape shape, const Eigen::Vector3d& p_W_m,
                             const Eigen::Vector3f& rgb = SceneObstacle{}.rgb);

struct SceneDescription {
  // One mesh per vehicle, in SceneSnapshot::vehicles order: body frame B, parts named
  // rotor_1..rotor_4 spin visually. Vehicles sharing a mesh share its GPU copy.
  std::vector<std::shared_ptr<const MeshAsset>> vehicles;
  std::vector<SceneObstacle> obstacles;
  double ground_half_size_m = 200.0;                // ground plane z = 0 spans +-this in x and y [m]
  double checker_size_m = 1.0;                      // side of one ground square [m]
  Eigen::Vector3d light_dir_W{-0.35, -0.25, -1.0};  // direction the sunlight travels (normalised on use)
  double shadow_extent_m = 12.0;                    // half width of the shadow-mapped square around the vehicle [m]
};

// One default vehicle (VehicleDesc: assets/meshes/quadcopter.glb) and no obstacles.
SceneDescription default_scene();

struct HudText {
  bool enabled = true;
  std::string scenario;                  // shown verbatim
  std::string controller;                // shown verbatim
  std::vector<std::string> extra_lines;  // appended below the standard lines
};

// One vehicle in one frame.
struct VehicleSnapshot {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();              // centre of mass [m]
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();   // attitude
  Eigen::Vector4d rotor_angle_rad = Eigen::Vector4d::Zero();  // visual spin angles, see rotor_spin.hpp [rad]
  std::vector<Eigen::Vector3d> trail_W;                       // past CoM positions, oldest first [m]
  // The air's velocity at the vehicle, world frame, shown by the HUD; none in still air [m/s].
  std::optional<Eigen::Vector3d> wind_W_m_s;
  bool visible = true;  // false for an onboard camera, which sees the world, not its own airframe
};

struct SceneSnapshot {
  double t_s = 0.0;                           // sim time [s]
  std::vector<VehicleSnapshot> vehicles{1};   // parallel to SceneDescription::vehicles
  int focus = 0;                              // the vehicle the HUD reads out and the shadows centre on
  std::vector<Eigen::Vector3d> markers_W;     // reference / waypoint positions [m]
  bool contact_flash = false;                 // a collision event fired this frame
  HudText hud;

  VehicleSnapshot& focused() { return vehicles.at(static_cast<std::size_t>(focus)); }
  const VehicleSnapshot& focused() const { return vehicles.at(static_cast<std::size_t>(focus)); }
};

}  // namespace quadsim
