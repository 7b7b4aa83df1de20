// The Bullet backend: a btDiscreteDynamicsWorld in double precision, stepped exactly
// once per tick with one fixed internal step. The force model's wrench goes on each
// vehicle in the pre-tick callback; Bullet adds gravity, its implicit w x (I w) term, and
// the contact impulses, then integrates semi-implicit Euler.
//
// The shapes (the vehicles' hulls, the ground, the obstacles and their BVHs) belong to
// the model (CollisionAssets) and are shared by every SimData's world; a world holds only
// bodies, which reset() takes out and puts back so that the world starts as if new.

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <type_traits>

#include "quadsim/engine/detail/bullet_convert.hpp"
#include "quadsim/engine/detail/bullet_shapes.hpp"
#include "quadsim/engine/detail/physics.hpp"

namespace quadsim {

// The static world's shapes and every vehicle's compound, immutable once built.
struct CollisionAssets {
  std::vector<std::shared_ptr<const VehicleShape>> vehicles;     // per vehicle (cached_vehicle_shape)
  std::unique_ptr<GroundShape> ground;                           // null without a ground
  std::vector<std::unique_ptr<btTriangleMesh>> triangle_meshes;  // referenced by the BVH shapes
  std::vector<std::unique_ptr<btCollisionShape>> obstacles;      // per obstacle
};

namespace {

// Margin of static boxes and cylinders. Bullet keeps it inside their half extents, so it
// only rounds their edges (by this radius); the default 0.04 m would round a 5 cm box.
constexpr double kStaticMargin_m = 1e-3;

// Bullet's default pools hold 4096 contact manifolds and 4096 collision algorithms, about
// 8 MB written when a world is built: for worlds of a few bodies that was most of the
// cost of building one (a VecEnv of 256 environments, a sweep's samples). Past its pools
// Bullet allocates from the heap (the dispatcher's default), so a crowded world still
// works; the pools only save allocations.
btDefaultCollisionConstructionInfo collision_pools() {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = 256;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 256;
  return info;
}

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

// A ray that hits everything but one body: the sensing vehicle's own.
struct RayExcept final : btCollisionWorld::ClosestRayResultCallback {
  RayExcept(const btVector3& from, const btVector3& to, const btCollisionObject* self)
      : ClosestRayResultCallback(from, to), self_(self) {}
  bool needsCollision(btBroadphaseProxy* proxy) const override {
    return proxy->m_clientObject != self_ && ClosestRayResultCallback::needsCollision(proxy);
  }

 private:
  const btCollisionObject* self_;
};

class BulletBackend final : public PhysicsBackend {
 public:
  explicit BulletBackend(const PhysicsSetup& setup);
  ~BulletBackend() override;
  BulletBackend(const BulletBackend&) = delete;
  BulletBackend& operator=(const BulletBackend&) = delete;

  void reset(std::span<const RigidBodyState> states) override;
  void set_state(int vehicle, const RigidBodyState& state) override;
  RigidBodyState state(int vehicle) const override;
  void step(std::span<const RotorState> rotors, std::span<const AirOverStep> air, double dt_s) override;
  const std::vector<ContactSample>& touching() const override { return touching_; }
  std::optional<double> cast_ray_m(int vehicle, const Eigen::Vector3d& from_W,
                                   const Eigen::Vector3d& to_W) const override;
  std::optional<double> height_above_surface_m(int vehicle, const Eigen::Vector3d& p_W,
                                               double reach_m) const override {
    return cast_ray_m(vehicle, p_W, p_W - Eigen::Vector3d(0.0, 0.0, reach_m));
  }

 private:
  struct Vehicle {
    AirframeParams airframe;
    AirframeParams airframe_without_rotor_inertia;  // for body_wrench without the rotor terms
    Material material;
    int body_id = 0;
    std::unique_ptr<btRigidBody> body;
    RotorState rotors;           // this tick's rotor speeds, linear over the tick
    AirOverStep air;             // this tick's air (sim.hpp's SimData::air)
    btVector3 p0_W, v0_W, w0_W;  // motion at the start of the tick, for contact speeds
  };

  static void pre_tick(btDynamicsWorld* world, btScalar dt_s);
  void apply_wrench(Vehicle& v, double dt_s) const;
  void add_static(btCollisionShape* shape, const btTransform& X_WO, const Material& material, int id);
  std::unique_ptr<btRigidBody> vehicle_body(int vehicle, const RigidBodyState& s) const;
  void add_all();
  void remove_all();
  void collect_contacts();
  void add_point(int vehicle, const btManifoldPoint& pt, bool vehicle_is_a, int other_id);
  btVector3 point_velocity_W(int body_id, const btVector3& p_W) const;

  std::shared_ptr<const CollisionAssets> assets_;  // shapes outlive the bodies that use them
  btDefaultCollisionConfiguration collision_config_{collision_pools()};
  btCollisionDispatcher dispatcher_{&collision_config_};
  btDbvtBroadphase broadphase_;
  btSequentialImpulseConstraintSolver solver_;
  btDiscreteDynamicsWorld world_{&dispatcher_, &broadphase_, &solver_, &collision_config_};
  std::vector<std::unique_ptr<btRigidBody>> statics_;  // ground, then the obstacles
  std::vector<Vehicle> vehicles_;
  double substep_offset_s_ = 0.0;  // time into the tick of the current internal step [s]

  // The representative point of a pair: the largest impulse, then the deepest.
  struct PointRank {
    double impulse_N_s;
    double distance_m;
    bool beats(const PointRank& o) const {
      return impulse_N_s > o.impulse_N_s || (impulse_N_s == o.impulse_N_s && distance_m < o.distance_m);
    }
  };
  std::vector<ContactSample> touching_;  // sorted by vehicle, then other_id
  std::vector<PointRank> best_;          // parallel to touching_
};

BulletBackend::BulletBackend(const PhysicsSetup& setup) : assets_(setup.collision) {
  configure_world(world_, to_bt(setup.g_W_m_s2));
  world_.setInternalTickCallback(&BulletBackend::pre_tick, this, /*isPreTick=*/true);
  if (assets_->ground) add_static(assets_->ground.get(), btTransform::getIdentity(), setup.ground.material, 0);
  for (std::size_t i = 0; i < setup.obstacles.size(); ++i) {
    const Obstacle& o = setup.obstacles[i];
    add_static(assets_->obstacles[i].get(), to_bt(o.q_WO, o.p_W_m), o.material, static_cast<int>(i) + 1);
  }
  for (std::size_t v = 0; v < setup.vehicles.size(); ++v) {
    const PhysicsVehicle& pv = setup.vehicles[v];
    Vehicle& vehicle = vehicles_.emplace_back();
    vehicle.airframe = *pv.airframe;
    vehicle.airframe_without_rotor_inertia = *pv.airframe;
    vehicle.airframe_without_rotor_inertia.rotor_inertia_kg_m2 = 0.0;
    vehicle.material = pv.material;
    vehicle.body_id = setup.vehicle_body_id(static_cast<int>(v));
    vehicle.body = vehicle_body(static_cast<int>(v), pv.initial);
  }
  for (Vehicle& v : vehicles_) world_.addRigidBody(v.body.get());
}

BulletBackend::~BulletBackend() { remove_all(); }

void BulletBackend::add_static(btCollisionShape* shape, const btTransform& X_WO, const Material& material, int id) {
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape);
  info.m_startWorldTransform = X_WO;
  info.m_friction = material.friction;
  info.m_restitution = material.restitution;
  auto body = std::make_unique<btRigidBody>(info);
  body->setUserIndex(id);
  world_.addRigidBody(body.get());  // mass 0: the StaticFilter group
  statics_.push_back(std::move(body));
}

std::unique_ptr<btRigidBody> BulletBackend::vehicle_body(int v, const RigidBodyState& s) const {
  const Vehicle& vehicle = vehicles_[static_cast<std::size_t>(v)];
  btCompoundShape* compound = assets_->vehicles[static_cast<std::size_t>(v)]->compound.get();
  // Mass and principal inertia from the airframe, never from the mesh.
  btRigidBody::btRigidBodyConstructionInfo info(vehicle.airframe.mass_kg, nullptr, compound,
                                                to_bt(vehicle.airframe.inertia_kg_m2));
  info.m_startWorldTransform = to_bt(s.q_WB, s.p_W);
  info.m_linearDamping = 0.0;
  info.m_angularDamping = 0.0;
  info.m_friction = vehicle.material.friction;
  info.m_restitution = vehicle.material.restitution;
  auto body = std::make_unique<btRigidBody>(info);
  body->setUserIndex(vehicle.body_id);
  body->setActivationState(DISABLE_DEACTIVATION);
  // Implicit w x (I w) in the body frame (Bullet's default, stated here because the
  // force model relies on it: body_wrench adds only the rotor term).
  body->setFlags(BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
  body->setLinearVelocity(to_bt(s.v_W));
  body->setAngularVelocity(to_bt(s.q_WB * s.w_B));  // Bullet's angular velocity is in W
  return body;
}

void BulletBackend::remove_all() {
  // In reverse order of adding; the world's destructor would touch bodies still in it.
  for (auto v = vehicles_.rbegin(); v != vehicles_.rend(); ++v) world_.removeRigidBody(v->body.get());
  for (auto s = statics_.rbegin(); s != statics_.rend(); ++s) world_.removeRigidBody(s->get());
}

void BulletBackend::add_all() {
  for (auto& s : statics_) world_.addRigidBody(s.get());
  for (Vehicle& v : vehicles_) world_.addRigidBody(v.body.get());
}

void BulletBackend::reset(std::span<const RigidBodyState> states) {
  // Out with every body, so that the broadphase, pair cache and contact manifolds are
  // empty and the broadphase's counters can start again; new vehicle bodies; back in the
  // order of construction. The world, its pools and the model's shapes and BVHs stay: the
  // next episode runs as on a new world, bit for bit.
  remove_all();
  broadphase_.resetPool(&dispatcher_);
  solver_.reset();
  for (std::size_t v = 0; v < vehicles_.size(); ++v) vehicles_[v].body = vehicle_body(static_cast<int>(v), states[v]);
  add_all();
  touching_.clear();
  best_.clear();
}

void BulletBackend::set_state(int vehicle, const RigidBodyState& s) {
  btRigidBody& body = *vehicles_[static_cast<std::size_t>(vehicle)].body;
  world_.getBroadphase()->getOverlappingPairCache()->cleanProxyFromPairs(body.getBroadphaseHandle(), &dispatcher_);
  body.setCenterOfMassTransform(to_bt(s.q_WB, s.p_W));
  body.setInterpolationWorldTransform(body.getCenterOfMassTransform());
  body.setLinearVelocity(to_bt(s.v_W));
  body.setAngularVelocity(to_bt(s.q_WB * s.w_B));
  body.setInterpolationLinearVelocity(body.getLinearVelocity());
  body.setInterpolationAngularVelocity(body.getAngularVelocity());
  body.clearForces();
  world_.updateSingleAabb(&body);
}

RigidBodyState BulletBackend::state(int vehicle) const {
  const btRigidBody& body = *vehicles_[static_cast<std::size_t>(vehicle)].body;
  // The body's own transform, not an interpolated motion state.
  const btTransform& X_WB = body.getCenterOfMassTransform();
  RigidBodyState s;
  s.p_W = to_eigen(X_WB.getOrigin());
  s.q_WB = to_eigen(X_WB.getRotation());
  if (s.q_WB.w() < 0.0) s.q_WB.coeffs() = -s.q_WB.coeffs();  // one sign for the same rotation
  s.v_W = to_eigen(body.getLinearVelocity());
  s.w_B = to_eigen(X_WB.getBasis().transpose() * body.getAngularVelocity());
  return s;
}

void BulletBackend::pre_tick(btDynamicsWorld* world, btScalar dt_s) {
  auto* self = static_cast<BulletBackend*>(world->getWorldUserInfo());
  for (Vehicle& v : self->vehicles_) self->apply_wrench(v, dt_s);
  self->substep_offset_s_ += dt_s;
}

void BulletBackend::apply_wrench(Vehicle& v, double dt_s) const {
  btRigidBody& body = *v.body;
  const btTransform& X_WB = body.getCenterOfMassTransform();
  const Eigen::Matrix3d R_WB = to_eigen(X_WB.getBasis());
  const Eigen::Vector3d v_W = to_eigen(body.getLinearVelocity());
  const Eigen::Vector3d w_B = R_WB.transpose() * to_eigen(body.getAngularVelocity());
  const RotorState rotors = rotors_at(v.rotors, substep_offset_s_);
  // Thrust, drag and the rotors' drag torque: the force model without rotor inertia.
  const BodyWrench wrench = body_wrench(v.airframe_without_rotor_inertia, R_WB, v_W, w_B, rotors,
                                        v.air.at(to_eigen(X_WB.getOrigin()), substep_offset_s_));
  // The rotors' terms as the exact reaction to their momentum's change over the step
  // (models/force_model.hpp): body plus rotor momentum is conserved step by step.
  const Eigen::Vector3d tau_W_Nm = R_WB * wrench.tau_B_Nm + rotor_momentum_torque_W(v.airframe, R_WB, w_B, wrench.tau_B_Nm, rotors, dt_s);
  // Bullet clears forces only once per stepSimulation: start each internal step from
  // gravity alone, so that the wrench is never accumulated twice.
  body.clearForces();
  body.applyGravity();
  body.applyCentralForce(to_bt(wrench.f_W_N));
  body.applyTorque(to_bt(tau_W_Nm));  // Bullet torques are in W
}

void BulletBackend::step(std::span<const RotorState> rotors, std::span<const AirOverStep> air, double dt_s) {
  for (std::size_t i = 0; i < vehicles_.size(); ++i) {
    Vehicle& v = vehicles_[i];
    v.rotors = rotors[i];
    v.air = air[i];
    v.p0_W = v.body->getCenterOfMassPosition();
    v.v0_W = v.body->getLinearVelocity();
    v.w0_W = v.body->getAngularVelocity();
  }
  substep_offset_s_ = 0.0;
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
    const int id0 = manifold->getBody0()->getUserIndex(), id1 = manifold->getBody1()->getUserIndex();
    const int first_vehicle_id = vehicles_.front().body_id;
    if (id0 < first_vehicle_id && id1 < first_vehicle_id) continue;
    // The pair's vehicle is the one with the lower id: the only one, or the first of two.
    const bool vehicle_is_a = id0 >= first_vehicle_id && (id1 < first_vehicle_id || id0 < id1);
    const int vehicle = (vehicle_is_a ? id0 : id1) - first_vehicle_id;
    for (int j = 0; j < manifold->getNumContacts(); ++j) {
      add_point(vehicle, manifold->getContactPoint(j), vehicle_is_a, vehicle_is_a ? id1 : id0);
    }
  }
}

void BulletBackend::add_point(int vehicle, const btManifoldPoint& pt, bool vehicle_is_a, int other_id) {
  // Touching: penetrating, or a speculative point the solver had to push on.
  const PointRank rank{pt.getAppliedImpulse(), pt.getDistance()};
  if (rank.distance_m > 0.0 && rank.impulse_N_s <= 0.0) return;
  const auto pos = std::lower_bound(
      touching_.begin(), touching_.end(), std::pair(vehicle, other_id),
      [](const ContactSample& c, const std::pair<int, int>& key) { return std::pair(c.vehicle, c.other_id) < key; });
  const auto k = static_cast<std::size_t>(pos - touching_.begin());
  if (pos == touching_.end() || pos->vehicle != vehicle || pos->other_id != other_id) {
    touching_.insert(pos, ContactSample{.vehicle = vehicle, .other_id = other_id});
    best_.insert(best_.begin() + static_cast<std::ptrdiff_t>(k), PointRank{-1.0, 0.0});
  }
  ContactSample& c = touching_[k];
  c.normal_impulse_N_s += rank.impulse_N_s;
  if (!rank.beats(best_[k])) return;
  best_[k] = rank;
  // m_normalWorldOnB points from B to A.
  c.n_W = to_eigen(vehicle_is_a ? pt.m_normalWorldOnB : -pt.m_normalWorldOnB);
  c.p_W_m = to_eigen(vehicle_is_a ? pt.getPositionWorldOnB() : pt.getPositionWorldOnA());
  c.part = vehicle_is_a ? pt.m_index0 : pt.m_index1;  // compound child index = mesh part index
  c.other_part = other_id >= vehicles_.front().body_id ? (vehicle_is_a ? pt.m_index1 : pt.m_index0) : -1;
  const btVector3 p_W = to_bt(c.p_W_m);
  c.relative_speed_m_s = (point_velocity_W(vehicles_[static_cast<std::size_t>(vehicle)].body_id, p_W) - point_velocity_W(other_id, p_W)).norm();
}

// The velocity at the tick's start of body `body_id`'s point at p_W: zero for the ground
// and the obstacles.
btVector3 BulletBackend::point_velocity_W(int body_id, const btVector3& p_W) const {
  const int vehicle = body_id - vehicles_.front().body_id;
  if (vehicle < 0) return btVector3(0, 0, 0);
  const Vehicle& v = vehicles_[static_cast<std::size_t>(vehicle)];
  return v.v0_W + v.w0_W.cross(p_W - v.p0_W);
}

std::optional<double> BulletBackend::cast_ray_m(int vehicle, const Eigen::Vector3d& from_W,
                                                const Eigen::Vector3d& to_W) const {
  RayExcept hit(to_bt(from_W), to_bt(to_W), vehicles_[static_cast<std::size_t>(vehicle)].body.get());
  world_.rayTest(hit.m_rayFromWorld, hit.m_rayToWorld, hit);
  if (!hit.hasHit()) return std::nullopt;
  const double length_m = (to_W - from_W).norm();
  const double range_m = hit.m_closestHitFraction * length_m;
  // Another vehicle's hulls are inflated by their margin, outward along the surface
  // normal: the mesh lies margin / cos(incidence) further along the ray (capped at 60
  // degrees from the normal, where the correction is twice the margin).
  const int other = hit.m_collisionObject->getUserIndex() - vehicles_.front().body_id;
  if (other < 0) return range_m;
  const double cos_incidence = std::abs(to_eigen(hit.m_hitNormalWorld).dot((to_W - from_W) / length_m));
  return range_m + assets_->vehicles[static_cast<std::size_t>(other)]->margin_m / std::max(cos_incidence, 0.5);
}

// A vehicle compound per mesh and margin, shared by every model in the process: a swarm
// of one airframe has one, and a sweep that loads a scenario a thousand times builds its
// hulls once (they are 40 % of loading a scenario). The 16 most recently used are kept;
// each keeps its mesh alive, so that the mesh's address names it.
std::shared_ptr<const VehicleShape> cached_vehicle_shape(const std::shared_ptr<const MeshAsset>& mesh,
                                                         double margin_m) {
  constexpr std::size_t kKept = 16;
  static std::mutex mutex;
  static std::vector<std::shared_ptr<const VehicleShape>> recent;  // most recent last
  const std::lock_guard lock(mutex);
  const auto hit = std::find_if(recent.begin(), recent.end(),
                                [&](const auto& shape) { return shape->mesh == mesh && shape->margin_m == margin_m; });
  std::shared_ptr<const VehicleShape> shape;
  if (hit != recent.end()) {
    shape = *hit;
    recent.erase(hit);
  } else {
    auto built = std::make_shared<VehicleShape>(make_vehicle_shape(*mesh, margin_m));
    built->mesh = mesh;
    shape = std::move(built);
    if (recent.size() == kKept) recent.erase(recent.begin());
  }
  recent.push_back(shape);
  return shape;
}

}  // namespace

std::shared_ptr<const CollisionAssets> make_collision_assets(const PhysicsSetup& setup) {
  auto assets = std::make_shared<CollisionAssets>();
  double reach_m = 0.0;
  for (const PhysicsVehicle& v : setup.vehicles) {
    assets->vehicles.push_back(cached_vehicle_shape(v.mesh, v.collision_margin_m));
    reach_m = std::max(reach_m, ground_reach_m(*assets->vehicles.back()->compound));
  }
  if (setup.ground.enabled) assets->ground = std::make_unique<GroundShape>(setup.ground, reach_m);
  for (std::size_t i = 0; i < setup.obstacles.size(); ++i) {
    std::unique_ptr<btCollisionShape> shape = primitive_shape(setup.obstacles[i].shape);
    if (!shape) {
      assets->triangle_meshes.push_back(triangle_mesh(*setup.obstacle_meshes[i]));
      shape = std::make_unique<btBvhTriangleMeshShape>(assets->triangle_meshes.back().get(),
                                                       /*useQuantizedAabbCompression=*/true);
    }
    assets->obstacles.push_back(std::move(shape));
  }
  return assets;
}

std::optional<std::pair<int, int>> first_overlapping_vehicles(const PhysicsSetup& setup) {
  const std::shared_ptr<const CollisionAssets> assets = setup.collision ? setup.collision : make_collision_assets(setup);
  btDefaultCollisionConfiguration config(collision_pools());
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btCollisionWorld world(&dispatcher, &broadphase, &config);
  std::vector<std::unique_ptr<btCollisionObject>> objects;
  for (int v = 0; v < static_cast<int>(setup.vehicles.size()); ++v) {
    const RigidBodyState& s = setup.vehicles[static_cast<std::size_t>(v)].initial;
    auto& object = objects.emplace_back(std::make_unique<btCollisionObject>());
    object->setCollisionShape(assets->vehicles[static_cast<std::size_t>(v)]->compound.get());
    object->setWorldTransform(to_bt(s.q_WB, s.p_W));
    object->setUserIndex(v);
    world.addCollisionObject(object.get());
  }
  world.performDiscreteCollisionDetection();
  std::optional<std::pair<int, int>> first;
  for (int i = 0; i < dispatcher.getNumManifolds(); ++i) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(i);
    bool overlap = false;
    for (int j = 0; j < manifold->getNumContacts(); ++j) overlap |= manifold->getContactPoint(j).getDistance() < 0.0;
    const int a = manifold->getBody0()->getUserIndex(), b = manifold->getBody1()->getUserIndex();
    const std::pair pair(std::min(a, b), std::max(a, b));
    if (overlap && (!first || pair < *first)) first = pair;
  }
  for (auto& object : objects) world.removeCollisionObject(object.get());
  return first;
}

std::unique_ptr<PhysicsBackend> make_bullet_backend(const PhysicsSetup& setup) {
  return std::make_unique<BulletBackend>(setup);
}

}  // namespace quadsim
