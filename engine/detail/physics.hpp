#pragma once
// Engine-internal: the interface both integrators implement, and what they are built from.
// Bullet-free, so that sim.cpp is the same tick for either backend; it knows nothing of the
// tick (rates, sensors, commands): sim.cpp hands it a PhysicsSetup.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <span>
#include <vector>
#include <utility>

#include "quadsim/models/airframe.hpp"
#include "quadsim/models/force_model.hpp"
#include "quadsim/models/rigid_body.hpp"
#include "quadsim/world/mesh.hpp"
#include "quadsim/world/scene.hpp"

namespace quadsim {

struct CollisionAssets;  // the static world's Bullet shapes (bullet_shapes.hpp)

// One vehicle as a body: what a backend needs of it.
struct PhysicsVehicle {
  const AirframeParams* airframe = nullptr;  // mass, inertia, rotors: the force model's parameters
  Material material;
  RigidBodyState initial;                    // its pose and motion at the start
  std::shared_ptr<const MeshAsset> mesh;     // its collision geometry in the body frame (Bullet only)
  double collision_margin_m = 0.0;           // [m]
};

// What a backend is built from: a view of the model (physics_setup in sim.cpp), valid while
// the backend is constructed; a backend copies what it keeps.
struct PhysicsSetup {
  Eigen::Vector3d g_W_m_s2 = Eigen::Vector3d::Zero();
  GroundDesc ground;
  std::span<const Obstacle> obstacles;
  std::span<const std::shared_ptr<const MeshAsset>> obstacle_meshes;  // per obstacle; null for primitives
  std::vector<PhysicsVehicle> vehicles;
  std::shared_ptr<const CollisionAssets> collision;  // built by make_collision_assets (Bullet only)

  // The body ids of SimModel: 0 the ground, 1..n the obstacles, then the vehicles.
  int vehicle_body_id(int vehicle) const { return 1 + static_cast<int>(obstacles.size()) + vehicle; }
};

// One vehicle/other-body pair touching during the last step (see ContactEvent).
struct ContactSample {
  int vehicle = 0;
  int other_id = 0;     // PhysicsSetup::vehicle_body_id's ids; a vehicle's is above `vehicle`'s
  int part = -1;        // index into the vehicle's mesh parts
  int other_part = -1;  // index into the other vehicle's mesh parts; -1 for the ground and obstacles
  Eigen::Vector3d p_W_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d n_W = Eigen::Vector3d::Zero();
  double normal_impulse_N_s = 0.0;
  double relative_speed_m_s = 0.0;
};

class PhysicsBackend {
 public:
  virtual ~PhysicsBackend() = default;
  // Every vehicle at these states (one per vehicle), nothing touching, as if just built.
  virtual void reset(std::span<const RigidBodyState> states) = 0;
  virtual void set_state(int vehicle, const RigidBodyState& state) = 0;
  virtual RigidBodyState state(int vehicle) const = 0;
  // Advances dt_s with each vehicle's rotor speeds varying linearly over the step, in its
  // air (the held part constant over the step, the field where the backend evaluates the
  // force model); the wrench is the force model's, evaluated by the backend on its own state.
  virtual void step(std::span<const RotorState> rotors, std::span<const AirOverStep> air, double dt_s) = 0;
  // Pairs touching in the last step, ordered by vehicle, then other_id.
  virtual const std::vector<ContactSample>& touching() const = 0;
  // Distance [m] along the segment to the first body hit, ignoring the vehicle itself.
  virtual std::optional<double> cast_ray_m(int vehicle, const Eigen::Vector3d& from_W,
                                           const Eigen::Vector3d& to_W) const = 0;
  // The height [m] of p_W above the first surface straight below it, within reach_m,
  // ignoring the vehicle itself: the ground and the obstacles on Bullet, the flat ground
  // (if enabled) on the analytical backend.
  virtual std::optional<double> height_above_surface_m(int vehicle, const Eigen::Vector3d& p_W,
                                                       double reach_m) const = 0;
};

std::unique_ptr<PhysicsBackend> make_bullet_backend(const PhysicsSetup& setup);
std::unique_ptr<PhysicsBackend> make_analytical_backend(const PhysicsSetup& setup);

// The static world's Bullet shapes, built once per model (in bullet_backend.cpp) and
// shared by every SimData's world.
std::shared_ptr<const CollisionAssets> make_collision_assets(const PhysicsSetup& setup);

// The first pair of vehicles (i < j, in that order) whose collision shapes overlap at
// their initial poses, by Bullet's narrowphase (either backend: the analytical one has
// no contacts, but vehicles inside each other are still not a start).
std::optional<std::pair<int, int>> first_overlapping_vehicles(const PhysicsSetup& setup);

}  // namespace quadsim
