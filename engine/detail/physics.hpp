#pragma once
// Engine-internal: the interface both integrators implement. Bullet-free, so that sim.cpp
// is the same tick for either backend.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <span>
#include <vector>
#include <utility>

#include "quadsim/engine/sim.hpp"
#include "quadsim/models/force_model.hpp"

namespace quadsim {

// One vehicle/other-body pair touching during the last step (see ContactEvent).
struct ContactSample {
  int vehicle = 0;
  int other_id = 0;     // SimModel::body_name; a vehicle's id is above `vehicle`'s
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

std::unique_ptr<PhysicsBackend> make_bullet_backend(const SimModel& model);
std::unique_ptr<PhysicsBackend> make_analytical_backend(const SimModel& model);

// The static world's Bullet shapes, built once per model (make_collision_assets, in
// bullet_backend.cpp) and shared by every SimData's world.
std::shared_ptr<const CollisionAssets> make_collision_assets(const SimModel& model);

// The first pair of vehicles (i < j, in that order) whose collision shapes overlap at
// their initial poses, by Bullet's narrowphase (either backend: the analytical one has
// no contacts, but vehicles inside each other are still not a start).
std::optional<std::pair<int, int>> first_overlapping_vehicles(const SimModel& model);

}  // namespace quadsim
