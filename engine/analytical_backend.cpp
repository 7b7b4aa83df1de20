// The analytical backend: RK4 of the Newton-Euler ODE (models/newton_euler), same force
// model as Bullet. It has no world: no ground, obstacles, contacts or ray hits.

#include "engine/physics.hpp"
#include "models/newton_euler.hpp"

namespace quadsim {

namespace {

class AnalyticalBackend final : public PhysicsBackend {
 public:
  explicit AnalyticalBackend(const SimModel& model)
      : airframe_(model.config.airframe), g_W_(model.config.world.g_W_m_s2), state_(model.config.initial.state) {}

  RigidBodyState state() const override { return state_; }
  void step(const RotorState& rotors, double dt_s) override {
    state_ = newton_euler::step(airframe_, g_W_, state_, rotors, dt_s);
  }
  const std::vector<ContactSample>& touching() const override { return none_; }
  std::optional<double> cast_ray_m(const Eigen::Vector3d&, const Eigen::Vector3d&) const override {
    return std::nullopt;
  }

 private:
  AirframeParams airframe_;
  Eigen::Vector3d g_W_;
  RigidBodyState state_;
  std::vector<ContactSample> none_;
};

}  // namespace

std::unique_ptr<PhysicsBackend> make_analytical_backend(const SimModel& model) {
  return std::make_unique<AnalyticalBackend>(model);
}

}  // namespace quadsim
