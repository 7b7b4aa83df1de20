#pragma once
// Engine-internal: the interface both integrators implement. Bullet-free, so that
// sim.cpp is the same loop for either backend.

#include <memory>
#include <vector>

#include "engine/sensors.hpp"
#include "engine/sim.hpp"
#include "models/force_model.hpp"

namespace quadsim {

// One vehicle/other-body pair touching during the last step (see ContactEvent).
struct ContactSample {
  int other_id = 0;  // SimModel::body_name
  int part = -1;     // index into SimModel::vehicle_mesh.parts
  Eigen::Vector3d p_W_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d n_W = Eigen::Vector3d::Zero();
  double normal_impulse_N_s = 0.0;
  double relative_speed_m_s = 0.0;
};

class PhysicsBackend : public RayCaster {
 public:
  virtual RigidBodyState state() const = 0;
  // Advances dt_s with the rotor speeds varying linearly over the step; the wrench is
  // the force model's, evaluated by the backend on its own state.
  virtual void step(const RotorState& rotors, double dt_s) = 0;
  // Pairs touching in the last step, ordered by other_id.
  virtual const std::vector<ContactSample>& touching() const = 0;
};

std::unique_ptr<PhysicsBackend> make_bullet_backend(const SimModel& model);
std::unique_ptr<PhysicsBackend> make_analytical_backend(const SimModel& model);

}  // namespace quadsim
