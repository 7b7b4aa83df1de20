#pragma once
// Engine-internal: the Bullet collision set-up of the Bullet backend (the ground, the
// vehicle's compound, the world's settings). The benchmark's bare-Bullet baseline
// (bench/bench_engine.cpp) builds its world from these too, so that the baseline runs
// exactly the engine's ground and collision configuration.

#include <btBulletDynamicsCommon.h>

#include <memory>
#include <vector>

#include "quadsim/engine/detail/bullet_convert.hpp"
#include "quadsim/world/mesh.hpp"
#include "quadsim/world/scene.hpp"

namespace quadsim {

// The ground: Bullet's plane z_W = height_m, whose contact with a convex hull is exact
// and cheap, but with finite bounds. A btStaticPlaneShape's bounding box is infinite, so
// the broadphase paired it with the vehicle on every tick and the compound tested each
// of its hulls against it: 88 % of a Bullet step's instructions, in flight. These bounds
// are the square |x_W|, |y_W| <= half_size_m, from half_size_m below the surface up to
// reach_above_m above it. With reach_above_m at least the vehicle's contact breaking
// threshold, every hull close enough for Bullet to keep a (speculative) contact point is
// still tested against the plane, as with infinite bounds; higher up the ground costs
// nothing. Beyond the square there is no ground (make_model keeps the vehicles inside).
class GroundShape final : public btStaticPlaneShape {
 public:
  GroundShape(const GroundDesc& ground, double reach_above_m)
      : btStaticPlaneShape(btVector3(0, 0, 1), ground.height_m),
        min_G_(-ground.half_size_m, -ground.half_size_m, ground.height_m - ground.half_size_m),
        max_G_(ground.half_size_m, ground.half_size_m, ground.height_m + reach_above_m) {}

  void getAabb(const btTransform& X_WG, btVector3& min_W, btVector3& max_W) const override {
    btTransformAabb(min_G_, max_G_, 0.0, X_WG, min_W, max_W);
  }

 private:
  btVector3 min_G_, max_G_;  // bounds in the ground body's frame (the ground body sits at identity)
};

// How far above the ground a vehicle of this collision shape can be and still get
// contact points from Bullet (the dispatcher takes the smaller of the two shapes'
// thresholds; the ground's, scaled by its size, is the larger) [m].
inline double ground_reach_m(const btCollisionShape& vehicle) {
  return vehicle.getContactBreakingThreshold(gContactBreakingThreshold);
}

// The vehicle's collision shape: one convex hull per mesh part, in the body frame,
// child i = mesh part i, each inflated by margin_m. The compound is used as is:
// calculatePrincipalAxisTransform would move the body origin to the mesh's centroid, but
// the centre of mass is the body origin by definition.
struct VehicleShape {
  std::vector<std::unique_ptr<btConvexHullShape>> hulls;  // the compound's children
  std::unique_ptr<btCompoundShape> compound;
  double margin_m = 0.0;
  std::shared_ptr<const MeshAsset> mesh;  // what it was built from, if kept (the backend's cache)
};

inline VehicleShape make_vehicle_shape(const MeshAsset& mesh, double margin_m) {
  VehicleShape shape;
  shape.margin_m = margin_m;
  shape.compound =
      std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/true, static_cast<int>(mesh.parts.size()));
  for (const MeshPart& part : mesh.parts) {
    auto hull = std::make_unique<btConvexHullShape>();
    for (const Eigen::Vector3f& p : part.positions_m) hull->addPoint(to_bt(p), /*recalculateLocalAabb=*/false);
    hull->optimizeConvexHull();  // keep only hull vertices: fewer support-map evaluations
    hull->recalcLocalAabb();
    hull->setMargin(margin_m);
    shape.compound->addChildShape(btTransform::getIdentity(), hull.get());
    shape.hulls.push_back(std::move(hull));
  }
  shape.compound->setMargin(margin_m);
  return shape;
}

// World settings. Static bodies never move, so their bounding boxes are not recomputed
// every step: by default Bullet recomputes them and re-inserts each static proxy into
// the broadphase's moving set, where it is tested against the others again.
inline void configure_world(btDiscreteDynamicsWorld& world, const btVector3& g_W_m_s2) {
  // Bullet copies the world gravity into each body as it is added: set it first.
  world.setGravity(g_W_m_s2);
  world.setForceUpdateAllAabbs(false);
}

}  // namespace quadsim
