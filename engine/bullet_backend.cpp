// The Bullet backend: a btDiscreteDynamicsWorld in double precision, stepped exactly
// once per tick with one fixed internal step. The force model's wrench goes on the
// vehicle in the pre-tick callback; Bullet adds gravity, its implicit w x (I w) term,
// and the contact impulses, then integrates semi-implicit Euler.

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "engine/bullet_convert.hpp"
#include "engine/bullet_shapes.hpp"
#include "engine/physics.hpp"

namespace quadsim {

namespace {

// Margin of static boxes and cylinders. Bullet keeps it inside their half extents, so it
// only rounds their edges (by this radius); the default 0.04 m would round a 5 cm box.
constexpr double kStaticMargin_m = 1e-3;

std::unique_ptr<btCollisionShape> primitive_shape(const ObstacleShape& shape) {
  return std::visit(
      [](const auto& s) -> std::unique_ptr<btCollisionShape> {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, BoxShape>) {
          auto box = std::make_unique<btBoxShape>(to_bt(s.half_extents_m));
          box->setMargin(kStaticMargin_m);
          return box;
        } else if constexpr (std::is_same_v<S, SphereShape>) {
          return std::make_unique<btSphereShape>(s.radius_m);
        } else if constexpr (std::is_same_v<S, CylinderShape>) {
          auto cylinder = std::make_unique<btCylinderShapeZ>(btVector3(s.radius_m, s.radius_m, s.half_height_m));
          cylinder->setMargin(std::min(kStaticMargin_m, 0.5 * s.radius_m));
          return cylinder;
        } else if constexpr (std::is_same_v<S, CapsuleShape>) {
          // Bullet's capsule height is the distance between the cap centres.
          return std::make_unique<btCapsuleShapeZ>(s.radius_m, 2.0 * s.half_height_m);
        } else {
          return nullptr;  // MeshShape: built from its loaded asset
        }
      },
      shape);
}

// The third column of the rotation by angle_rad about the unit axis n (Rodrigues), with
// Eigen's AngleAxis::toRotationMatrix arithmetic, so that it is that column bit for bit.
Eigen::Vector3d rotated_unit_z(double angle_rad, const Eigen::Vector3d& n) {
  const double s = std::sin(angle_rad), c = std::cos(angle_rad);
  const Eigen::Vector3d cos1_n = (1.0 - c) * n;
  return {cos1_n.x() * n.z() + s * n.y(), cos1_n.y() * n.z() - s * n.x(), cos1_n.z() * n.z() + c};
}

std::unique_ptr<btTriangleMesh> triangle_mesh(const MeshAsset& asset) {
  auto mesh = std::make_unique<btTriangleMesh>(/*use32bitIndices=*/true, /*use4componentVertices=*/false);
  for (const MeshPart& part : asset.parts) {
    for (std::size_t i = 0; i + 2 < part.indices.size(); i += 3) {
      mesh->addTriangle(to_bt(part.positions_m[part.indices[i]]), to_bt(part.positions_m[part.indices[i + 1]]),
                        to_bt(part.positions_m[part.indices[i + 2]]));
    }
  }
  return mesh;
}

class BulletBackend final : public PhysicsBackend {
 public:
  explicit BulletBackend(const SimModel& model);
  ~BulletBackend() override;
  BulletBackend(const BulletBackend&) = delete;
  BulletBackend& operator=(const BulletBackend&) = delete;

  RigidBodyState state() const override;
  void step(const RotorState& rotors, double dt_s) override;
  const std::vector<ContactSample>& touching() const override { return touching_; }
  std::optional<double> cast_ray_m(const Eigen::Vector3d& from_W, const Eigen::Vector3d& to_W) const override;

 private:
  static void pre_tick(btDynamicsWorld* world, btScalar dt_s);
  void apply_wrench(double dt_s);
  Eigen::Vector3d rotor_momentum_torque_W(const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& w_B,
                                          const BodyWrench& wrench, double dt_s) const;
  void add_static(std::unique_ptr<btCollisionShape> shape, const btTransform& X_WO, const Material& material, int id);
  void add_vehicle(const SimModel& model, std::unique_ptr<btCompoundShape> compound);
  void collect_contacts();

  AirframeParams airframe_;
  AirframeParams airframe_without_rotor_inertia_;  // for body_wrench without the rotor terms
  btDefaultCollisionConfiguration collision_config_;
  btCollisionDispatcher dispatcher_{&collision_config_};
  btDbvtBroadphase broadphase_;
  btSequentialImpulseConstraintSolver solver_;
  btDiscreteDynamicsWorld world_{&dispatcher_, &broadphase_, &solver_, &collision_config_};
  // Owned here, referenced by Bullet: meshes outlive shapes, shapes outlive bodies.
  std::vector<std::unique_ptr<btTriangleMesh>> triangle_meshes_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  btRigidBody* vehicle_ = nullptr;

  RotorState rotors_;              // this tick's rotor speeds, linear over the tick
  double substep_offset_s_ = 0.0;  // time into the tick of the current internal step [s]
  // Vehicle motion at the start of the tick, for contact speeds (all in W).
  btVector3 p0_W_, v0_W_, w0_W_;
  // The representative point of a pair: the largest impulse, then the deepest.
  struct PointRank {
    double impulse_N_s;
    double distance_m;
    bool beats(const PointRank& o) const {
      return impulse_N_s > o.impulse_N_s || (impulse_N_s == o.impulse_N_s && distance_m < o.distance_m);
    }
  };
  std::vector<ContactSample> touching_;  // sorted by other_id
  std::vector<PointRank> best_;          // parallel to touching_
};

BulletBackend::BulletBackend(const SimModel& model)
    : airframe_(model.config.airframe), airframe_without_rotor_inertia_(model.config.airframe) {
  airframe_without_rotor_inertia_.rotor_inertia_kg_m2 = 0.0;
  const SimConfig& c = model.config;
  configure_world(world_, to_bt(c.world.g_W_m_s2));
  world_.setInternalTickCallback(&BulletBackend::pre_tick, this, /*isPreTick=*/true);

  // The vehicle's shape comes first because the ground's bounds depend on it; the
  // vehicle body is still added last.
  VehicleShape vehicle = make_vehicle_shape(model.vehicle_mesh, c.vehicle.collision_margin_m);
  if (c.world.ground.enabled) {
    add_static(make_ground_shape(c.world.ground, *vehicle.compound), btTransform::getIdentity(),
               c.world.ground.material, 0);
  }
  for (std::size_t i = 0; i < c.world.obstacles.size(); ++i) {
    const Obstacle& o = c.world.obstacles[i];
    std::unique_ptr<btCollisionShape> shape = primitive_shape(o.shape);
    if (!shape) {
      triangle_meshes_.push_back(triangle_mesh(model.obstacle_meshes[i]));
      shape =
          std::make_unique<btBvhTriangleMeshShape>(triangle_meshes_.back().get(), /*useQuantizedAabbCompression=*/true);
    }
    add_static(std::move(shape), to_bt(o.q_WO, o.p_W_m), o.material, static_cast<int>(i) + 1);
  }
  for (auto& hull : vehicle.hulls) shapes_.push_back(std::move(hull));
  add_vehicle(model, std::move(vehicle.compound));
}

BulletBackend::~BulletBackend() {
  // The world's destructor would touch bodies still in it; ours are destroyed first.
  for (auto& body : bodies_) world_.removeRigidBody(body.get());
}

void BulletBackend::add_static(std::unique_ptr<btCollisionShape> shape, const btTransform& X_WO,
                               const Material& material, int id) {
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape.get());
  info.m_startWorldTransform = X_WO;
  info.m_friction = material.friction;
  info.m_restitution = material.restitution;
  auto body = std::make_unique<btRigidBody>(info);
  body->setUserIndex(id);
  world_.addRigidBody(body.get());  // mass 0: StaticFilter group, which the rangefinder ray sees
  shapes_.push_back(std::move(shape));
  bodies_.push_back(std::move(body));
}

void BulletBackend::add_vehicle(const SimModel& model, std::unique_ptr<btCompoundShape> compound) {
  const SimConfig& c = model.config;
  const RigidBodyState& s0 = c.initial.state;
  // Mass and principal inertia from the airframe, never from the mesh.
  btRigidBody::btRigidBodyConstructionInfo info(c.airframe.mass_kg, nullptr, compound.get(),
                                                to_bt(c.airframe.inertia_kg_m2));
  info.m_startWorldTransform = to_bt(s0.q_WB, s0.p_W);
  info.m_linearDamping = 0.0;
  info.m_angularDamping = 0.0;
  info.m_friction = c.vehicle.material.friction;
  info.m_restitution = c.vehicle.material.restitution;
  auto body = std::make_unique<btRigidBody>(info);
  body->setUserIndex(-1);
  body->setActivationState(DISABLE_DEACTIVATION);
  // Implicit w x (I w) in the body frame (Bullet's default, stated here because the
  // force model relies on it: body_wrench adds only the rotor term).
  body->setFlags(BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
  body->setLinearVelocity(to_bt(s0.v_W));
  body->setAngularVelocity(to_bt(s0.q_WB * s0.w_B));  // Bullet's angular velocity is in W
  vehicle_ = body.get();
  world_.addRigidBody(vehicle_);
  shapes_.push_back(std::move(compound));
  bodies_.push_back(std::move(body));
}

RigidBodyState BulletBackend::state() const {
  // The body's own transform, not an interpolated motion state.
  const btTransform& X_WB = vehicle_->getCenterOfMassTransform();
  RigidBodyState s;
  s.p_W = to_eigen(X_WB.getOrigin());
  s.q_WB = to_eigen(X_WB.getRotation());
  if (s.q_WB.w() < 0.0) s.q_WB.coeffs() = -s.q_WB.coeffs();  // one sign for the same rotation
  s.v_W = to_eigen(vehicle_->getLinearVelocity());
  s.w_B = to_eigen(X_WB.getBasis().transpose() * vehicle_->getAngularVelocity());
  return s;
}

void BulletBackend::pre_tick(btDynamicsWorld* world, btScalar dt_s) {
  static_cast<BulletBackend*>(world->getWorldUserInfo())->apply_wrench(dt_s);
}

void BulletBackend::apply_wrench(double dt_s) {
  const btTransform& X_WB = vehicle_->getCenterOfMassTransform();
  const Eigen::Matrix3d R_WB = to_eigen(X_WB.getBasis());
  const Eigen::Vector3d v_W = to_eigen(vehicle_->getLinearVelocity());
  const Eigen::Vector3d w_B = R_WB.transpose() * to_eigen(vehicle_->getAngularVelocity());
  const RotorState rotors = rotors_at(rotors_, substep_offset_s_);
  // Thrust, drag and the rotors' drag torque: the force model without rotor inertia.
  const BodyWrench wrench = body_wrench(airframe_without_rotor_inertia_, R_WB, v_W, w_B, rotors);
  const Eigen::Vector3d tau_W_Nm = R_WB * wrench.tau_B_Nm + rotor_momentum_torque_W(R_WB, w_B, wrench, dt_s);
  // Bullet clears forces only once per stepSimulation: start each internal step from
  // gravity alone, so that the wrench is never accumulated twice.
  vehicle_->clearForces();
  vehicle_->applyGravity();
  vehicle_->applyCentralForce(to_bt(wrench.f_W_N));
  vehicle_->applyTorque(to_bt(tau_W_Nm));  // Bullet torques are in W
  substep_offset_s_ += dt_s;
}

Eigen::Vector3d BulletBackend::rotor_momentum_torque_W(const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& w_B,
                                                       const BodyWrench& wrench, double dt_s) const {
  // The force model's rotor terms -w_B x (h e_z) - (dh/dt) e_z are the reaction to the
  // change of the rotors' angular momentum h z_B in W. Applied at the step's start they
  // would be explicit Euler on a rotation, which pumps |L| at first order (0.3 % over 5 s
  // at 1 kHz). Instead the body gets exactly the opposite of that change over the step,
  //   tau_W dt = -(h(t+dt) R_WB(t+dt) - h(t) R_WB(t)) e_z,
  // with R_WB(t+dt) = R_WB exp(w_B(t+dt) dt) as Bullet will integrate it, and w_B(t+dt)
  // from one explicit step of I w' = tau_B - w x (I w + h e_z) - h' e_z. As dt -> 0 this
  // is the force model's torque; per step it conserves body + rotor momentum.
  const RotorState now = rotors_at(rotors_, substep_offset_s_);
  const double h0 = rotor_angular_momentum(airframe_, now.w_rad_s);
  const double h1 = rotor_angular_momentum(airframe_, now.w_rad_s + now.wdot_rad_s2 * dt_s);
  const Eigen::Vector3d& I = airframe_.inertia_kg_m2;
  const Eigen::Vector3d e_z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d tau_B = wrench.tau_B_Nm - w_B.cross(h0 * e_z) - (h1 - h0) / dt_s * e_z;
  const Eigen::Vector3d w1_B = w_B + dt_s * (tau_B - w_B.cross(I.cwiseProduct(w_B))).cwiseQuotient(I);
  const double w1_rad_s = w1_B.norm();
  const double angle_rad = w1_rad_s * dt_s;
  // Only z_B(t+dt) = R_WB exp(w1_B dt) e_z is needed, not the whole rotation.
  const Eigen::Vector3d dR_z = angle_rad > 0.0 ? rotated_unit_z(angle_rad, w1_B / w1_rad_s) : Eigen::Vector3d::UnitZ();
  // Named rather than inlined: Eigen would fold h1 into the product, (h1 R_WB) dR_z,
  // which rounds differently from the whole-rotation form, (R_WB dR).col(2).
  const Eigen::Vector3d z1_W = R_WB * dR_z;
  return -(h1 * z1_W - h0 * R_WB.col(2)) / dt_s;
}

void BulletBackend::step(const RotorState& rotors, double dt_s) {
  rotors_ = rotors;
  substep_offset_s_ = 0.0;
  p0_W_ = vehicle_->getCenterOfMassPosition();
  v0_W_ = vehicle_->getLinearVelocity();
  w0_W_ = vehicle_->getAngularVelocity();
  // maxSubSteps = 0: exactly one internal step of dt_s, with no time accumulator whose
  // round-off could skip or double a step.
  world_.stepSimulation(dt_s, 0, dt_s);
  collect_contacts();
}

void BulletBackend::collect_contacts() {
  touching_.clear();
  best_.clear();
  for (int i = 0; i < dispatcher_.getNumManifolds(); ++i) {
    const btPersistentManifold* manifold = dispatcher_.getManifoldByIndexInternal(i);
    const bool vehicle_is_a = manifold->getBody0() == vehicle_;
    if (!vehicle_is_a && manifold->getBody1() != vehicle_) continue;
    const int other_id = (vehicle_is_a ? manifold->getBody1() : manifold->getBody0())->getUserIndex();
    for (int j = 0; j < manifold->getNumContacts(); ++j) {
      const btManifoldPoint& pt = manifold->getContactPoint(j);
      // Touching: penetrating, or a speculative point the solver had to push on.
      const PointRank rank{pt.getAppliedImpulse(), pt.getDistance()};
      if (rank.distance_m > 0.0 && rank.impulse_N_s <= 0.0) continue;
      const auto pos = std::lower_bound(touching_.begin(), touching_.end(), other_id,
                                        [](const ContactSample& c, int id) { return c.other_id < id; });
      const auto k = static_cast<std::size_t>(pos - touching_.begin());
      if (pos == touching_.end() || pos->other_id != other_id) {
        touching_.insert(pos, ContactSample{.other_id = other_id});
        best_.insert(best_.begin() + static_cast<std::ptrdiff_t>(k), PointRank{-1.0, 0.0});
      }
      ContactSample& c = touching_[k];
      c.normal_impulse_N_s += rank.impulse_N_s;
      if (!rank.beats(best_[k])) continue;
      best_[k] = rank;
      // m_normalWorldOnB points from B to A.
      c.n_W = to_eigen(vehicle_is_a ? pt.m_normalWorldOnB : -pt.m_normalWorldOnB);
      c.p_W_m = to_eigen(vehicle_is_a ? pt.getPositionWorldOnB() : pt.getPositionWorldOnA());
      c.part = vehicle_is_a ? pt.m_index0 : pt.m_index1;  // compound child index = mesh part index
      c.relative_speed_m_s = (v0_W_ + w0_W_.cross(to_bt(c.p_W_m) - p0_W_)).norm();
    }
  }
}

std::optional<double> BulletBackend::cast_ray_m(const Eigen::Vector3d& from_W, const Eigen::Vector3d& to_W) const {
  btCollisionWorld::ClosestRayResultCallback hit(to_bt(from_W), to_bt(to_W));
  hit.m_collisionFilterMask = btBroadphaseProxy::StaticFilter;  // the world, not the vehicle itself
  world_.rayTest(hit.m_rayFromWorld, hit.m_rayToWorld, hit);
  if (!hit.hasHit()) return std::nullopt;
  return hit.m_closestHitFraction * (to_W - from_W).norm();
}

}  // namespace

std::unique_ptr<PhysicsBackend> make_bullet_backend(const SimModel& model) {
  return std::make_unique<BulletBackend>(model);
}

}  // namespace quadsim
