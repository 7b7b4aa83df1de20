// The analytical backend: RK4 of the Newton-Euler ODE (models/newton_euler), the same
// force model as Bullet, each vehicle on its own. It has no world: no ground, obstacles,
// contacts or ray hits. Its ground effect sees the flat ground.

#include "quadsim/engine/detail/physics.hpp"
#include "quadsim/models/newton_euler.hpp"

namespace quadsim {

namespace {

class AnalyticalBackend final : public PhysicsBackend {
 public:
  explicit AnalyticalBackend(const PhysicsSetup& setup) : g_W_(setup.g_W_m_s2), ground_(setup.ground) {
    for (const PhysicsVehicle& v : setup.vehicles) {
      airframes_.push_back(*v.airframe);
      states_.push_back(v.initial);
    }
  }

  void reset(std::span<const RigidBodyState> states) override { states_.assign(states.begin(), states.end()); }
  void set_state(int vehicle, const RigidBodyState& state) override {
    states_[static_cast<std::size_t>(vehicle)] = state;
  }
  RigidBodyState state(int vehicle) const override { return states_[static_cast<std::size_t>(vehicle)]; }
  void step(std::span<const RotorState> rotors, std::span<const AirOverStep> air, double dt_s) override {
    for (std::size_t v = 0; v < states_.size(); ++v) {
      states_[v] = newton_euler::step(airframes_[v], g_W_, states_[v], rotors[v], dt_s, air[v]);
    }
  }
  const std::vector<ContactSample>& touching() const override { return none_; }
  std::optional<double> cast_ray_m(int, const Eigen::Vector3d&, const Eigen::Vector3d&) const override {
    return std::nullopt;
  }
  std::optional<double> height_above_surface_m(int, const Eigen::Vector3d& p_W, double reach_m) const override {
    const double z_m = p_W.z() - ground_.height_m;
    if (!ground_.enabled || z_m >= reach_m) return std::nullopt;
    return std::max(z_m, 0.0);
  }

 private:
  Eigen::Vector3d g_W_;
  GroundDesc ground_;  // for the ground effect only: the vehicles fly through it
  std::vector<AirframeParams> airframes_;
  std::vector<RigidBodyState> states_;
  std::vector<ContactSample> none_;
};

}  // namespace

std::unique_ptr<PhysicsBackend> make_analytical_backend(const PhysicsSetup& setup) {
  return std::make_unique<AnalyticalBackend>(setup);
}

}  // namespace quadsim
