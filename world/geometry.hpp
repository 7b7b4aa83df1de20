#pragma once
// Analytic geometry of the world's descriptions, for clearance checks that need no
// physics: distances to primitive obstacles and the vehicle's bounding sphere.

#include <Eigen/Core>

#include "quadsim/world/mesh.hpp"
#include "quadsim/world/scene.hpp"

namespace quadsim {

// Radius of the sphere about the body origin that holds every vertex of the mesh [m].
double bounding_radius_m(const MeshAsset& mesh);

// Signed distance [m] from p_W to the surface of a primitive obstacle (negative inside).
// Throws std::invalid_argument for a mesh obstacle.
double distance_to_obstacle_m(const Obstacle& obstacle, const Eigen::Vector3d& p_W);

}  // namespace quadsim
