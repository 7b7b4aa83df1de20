#include "quadsim/world/scene.hpp"

namespace quadsim {

namespace {

// Meshes are single precision: a scale stays well inside float's range.
constexpr Range kMeshScale{0.0, 1e6, true};

}  // namespace

void describe(Binder& b, BoxShape& s) {
  b(s.half_extents_m, {"half_extents_m", "m", kPositive, "half sizes along x_O, y_O, z_O"});
}

void describe(Binder& b, SphereShape& s) { b(s.radius_m, {"radius_m", "m", kPositive}); }

void describe(Binder& b, CylinderShape& s) {
  b(s.radius_m, {"radius_m", "m", kPositive, "axis z_O"});
  b(s.half_height_m, {"half_height_m", "m", kPositive});
}

void describe(Binder& b, CapsuleShape& s) {
  b(s.radius_m, {"radius_m", "m", kPositive, "cylinder and end caps"});
  b(s.half_height_m, {"half_height_m", "m", kPositive, "the cylindrical section, caps excluded"});
}

void describe(Binder& b, MeshShape& s) {
  b(s.file, {"file", "-", kAny, "a static triangle mesh (any format assimp reads)", Presence::required});
  b(s.scale, {"scale", "-", kMeshScale, "e.g. 0.001 for millimetres"});
}

void describe(Binder& b, Material& m) {
  b(m.friction, {"friction", "-", kNonNegative, "Coulomb coefficient; Bullet multiplies the two bodies'"});
  b(m.restitution, {"restitution", "-", {0.0, 1.0}, "the fraction of the normal speed returned on impact"});
}

void describe(Binder& b, GroundDesc& g) {
  b(g.enabled, {"enabled", "-", kAny, "the plane z = height_m, named `ground` in contacts"});
  b(g.height_m, {"height_m", "m"});
  b(g.half_size_m, {"half_size_m", "m", kPositive,
                    "the ground is the square |x|, |y| <= half_size_m; at least limits.max_position_m + the "
                    "vehicle's radius, so that the divergence limit stops a run before the vehicle can leave it"});
  b(g.material, {"material", "", kAny, "as for `vehicle`"});
}

void describe(Binder& b, VehicleDesc& v) {
  b(v.mesh_file, {"mesh", "-", kAny, "collision (and render) mesh, one convex hull per part; inertia never comes from it"});
  b(v.mesh_scale, {"mesh_scale", "-", kMeshScale, "multiplies the file's coordinates"});
  b(v.collision_margin_m, {"collision_margin_m", "m", {0.0, 0.005, true}, "Bullet's hull inflation"});
  b(v.material, {"material"});
}

}  // namespace quadsim
