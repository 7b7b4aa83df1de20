#pragma once
// What is in the world, as plain data: gravity, the ground plane, named static obstacles,
// and a vehicle's collision geometry. The engine builds its Bullet world from this, the
// renderer its scene; neither this nor the renderer knows Bullet.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "quadsim/fields/fields.hpp"
#include "quadsim/world/assets.hpp"

namespace quadsim {

// Primitive shapes, each centred on its obstacle frame O.
struct BoxShape {
  Eigen::Vector3d half_extents_m{0.5, 0.5, 0.5};  // half sizes along x_O, y_O, z_O [m]
};
struct SphereShape {
  double radius_m = 0.5;  // [m]
};
struct CylinderShape {
  double radius_m = 0.5;       // [m]
  double half_height_m = 0.5;  // half length along z_O [m]
};
struct CapsuleShape {
  double radius_m = 0.25;      // radius of the cylinder and of both end caps [m]
  double half_height_m = 0.5;  // half length of the cylindrical section along z_O, caps excluded [m]
};
// A static triangle mesh (any file load_mesh reads), in O's frame after scaling.
struct MeshShape {
  std::filesystem::path file;
  double scale = 1.0;  // multiplies the file's coordinates, e.g. 0.001 for millimetres [-]
};
using ObstacleShape = std::variant<BoxShape, SphereShape, CylinderShape, CapsuleShape, MeshShape>;
template <>
struct VariantNames<ObstacleShape> {
  static constexpr std::string_view tag = "shape";
  static constexpr std::string_view doc = "centred on the obstacle frame O";
  static constexpr std::array<std::string_view, 5> names{"box", "sphere", "cylinder", "capsule", "mesh"};
};

// Contact materials: Bullet combines the two bodies' values as a product.
struct Material {
  double friction = 0.8;     // Coulomb coefficient [-]
  double restitution = 0.0;  // fraction of normal speed returned on impact [-]
};

struct Obstacle {
  std::string name;  // unique; contact events report it; "ground" is reserved
  ObstacleShape shape = BoxShape{};
  Eigen::Vector3d p_W_m = Eigen::Vector3d::Zero();           // origin of O in W [m]
  Eigen::Quaterniond q_WO = Eigen::Quaterniond::Identity();  // orientation of O in W
  Material material;
};

// The plane z_W = height_m over the square |x_W|, |y_W| <= half_size_m, named "ground"
// in contact events. Beyond the square there is no ground, so make_model requires it to
// cover every position the divergence limit allows (limits.max_position_m plus the
// vehicle's radius); the default covers the default limit.
struct GroundDesc {
  bool enabled = true;
  double height_m = 0.0;     // [m]
  double half_size_m = 1e5;  // half the side of the ground square [m]
  Material material;
};

struct WorldDesc {
  Eigen::Vector3d g_W_m_s2{0.0, 0.0, -9.81};  // gravity, inertial frame [m/s^2]
  GroundDesc ground;
  std::vector<Obstacle> obstacles;
};

// The vehicle's collision shape: one convex hull per part of the mesh (rotor discs
// included). The mesh frame is the body frame B; mass and inertia come from the
// airframe, never from the mesh.
// The arm length of the default vehicle meshes (assets/meshes/README.md): an airframe's
// default mesh is scaled by its arm length over this [m].
inline constexpr double kDefaultMeshArm_m = 0.225;

struct VehicleDesc {
  std::filesystem::path mesh_file = asset_path("meshes/quadcopter.glb");
  double mesh_scale = 1.0;           // [-]
  double collision_margin_m = 1e-3;  // Bullet inflates each hull by this; at most 5 mm [m]
  Material material;
};

inline constexpr const char* kGroundName = "ground";

// The fields, their units and ranges (fields/fields.hpp).
void describe(Binder& b, BoxShape& s);
void describe(Binder& b, SphereShape& s);
void describe(Binder& b, CylinderShape& s);
void describe(Binder& b, CapsuleShape& s);
void describe(Binder& b, MeshShape& s);
void describe(Binder& b, Material& m);
void describe(Binder& b, GroundDesc& g);
void describe(Binder& b, VehicleDesc& v);

}  // namespace quadsim
