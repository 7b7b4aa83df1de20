#include "quadsim/world/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace quadsim {

double bounding_radius_m(const MeshAsset& mesh) {
  double r2 = 0.0;
  for (const MeshPart& part : mesh.parts) {
    for (const Eigen::Vector3f& p : part.positions_m) r2 = std::max(r2, p.cast<double>().squaredNorm());
  }
  return std::sqrt(r2);
}

double distance_to_obstacle_m(const Obstacle& o, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p_O = o.q_WO.conjugate() * (p_W - o.p_W_m);
  // Outside: length of the positive parts; inside: the largest (least negative) part.
  const auto from_excess = [](const auto& excess) {
    return excess.maxCoeff() > 0.0 ? excess.cwiseMax(0.0).matrix().norm() : excess.maxCoeff();
  };
  if (const auto* box = std::get_if<BoxShape>(&o.shape)) {
    return from_excess((p_O.cwiseAbs() - box->half_extents_m).array());
  }
  if (const auto* sphere = std::get_if<SphereShape>(&o.shape)) return p_O.norm() - sphere->radius_m;
  if (const auto* cylinder = std::get_if<CylinderShape>(&o.shape)) {
    const Eigen::Array2d excess(p_O.head<2>().norm() - cylinder->radius_m, std::abs(p_O.z()) - cylinder->half_height_m);
    return from_excess(excess);
  }
  if (const auto* capsule = std::get_if<CapsuleShape>(&o.shape)) {
    const double z = std::clamp(p_O.z(), -capsule->half_height_m, capsule->half_height_m);
    return (p_O - Eigen::Vector3d(0.0, 0.0, z)).norm() - capsule->radius_m;
  }
  throw std::invalid_argument("no analytic distance to the mesh obstacle " + o.name);
}

}  // namespace quadsim
