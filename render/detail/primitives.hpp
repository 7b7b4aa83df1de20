#pragma once
// Triangle meshes of the obstacle primitives (and the propeller blades drawn over the
// rotor discs), in the shape's own frame, as engine MeshParts so they go through the
// same GPU path as loaded meshes. Cylinders and capsules have their axis along z.

#include <Eigen/Core>

#include "quadsim/world/mesh.hpp"

namespace quadsim {

MeshPart box_mesh(const Eigen::Vector3f& half_extents_m);
MeshPart cylinder_mesh(float radius_m, float half_height_m, int slices = 32);
// half_height_m is the half length of the cylindrical middle; 0 gives a sphere.
MeshPart capsule_mesh(float radius_m, float half_height_m, int slices = 32, int stacks = 16);
MeshPart sphere_mesh(float radius_m, int slices = 32, int stacks = 16);
// A flat ring in the xy plane about the origin, facing +z; inner radius 0 gives a disc.
MeshPart annulus_mesh(float inner_radius_m, float outer_radius_m, int slices = 48);

}  // namespace quadsim
