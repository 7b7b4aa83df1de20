#include "quadsim/render/detail/primitives.hpp"

#include <cmath>
#include <numbers>

namespace quadsim {
namespace {

std::uint32_t add_vertex(MeshPart& part, const Eigen::Vector3f& position_m, const Eigen::Vector3f& normal) {
  part.positions_m.push_back(position_m);
  part.normals.push_back(normal);
  return static_cast<std::uint32_t>(part.positions_m.size() - 1);
}

// Quad a-b-c-d, counter-clockwise seen from outside.
void add_quad(MeshPart& part, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  part.indices.insert(part.indices.end(), {a, b, c, a, c, d});
}

Eigen::Vector3f radial(float angle_rad) { return {std::cos(angle_rad), std::sin(angle_rad), 0.0f}; }

}  // namespace

MeshPart box_mesh(const Eigen::Vector3f& half_extents_m) {
  MeshPart part;
  part.name = "box";
  for (int axis = 0; axis < 3; ++axis) {
    for (const float side : {-1.0f, 1.0f}) {
      Eigen::Vector3f normal = Eigen::Vector3f::Zero();
      normal[axis] = side;
      // u, v span the face so that u x v = normal (counter-clockwise from outside).
      Eigen::Vector3f u = Eigen::Vector3f::Zero(), v = Eigen::Vector3f::Zero();
      u[(axis + 1) % 3] = 1.0f;
      v[(axis + 2) % 3] = side;
      const auto corner = [&](float su, float sv) {
        return add_vertex(part, (normal + su * u + sv * v).cwiseProduct(half_extents_m), normal);
      };
      add_quad(part, corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1));
    }
  }
  return part;
}

MeshPart cylinder_mesh(float radius_m, float half_height_m, int slices) {
  MeshPart part;
  part.name = "cylinder";
  const Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
  const std::uint32_t top_centre = add_vertex(part, half_height_m * up, up);
  const std::uint32_t bottom_centre = add_vertex(part, -half_height_m * up, -up);
  for (int i = 0; i < slices; ++i) {
    const float a0 = 2.0f * std::numbers::pi_v<float> * i / slices;
    const float a1 = 2.0f * std::numbers::pi_v<float> * (i + 1) / slices;
    const Eigen::Vector3f r0 = radius_m * radial(a0), r1 = radius_m * radial(a1);
    const Eigen::Vector3f h = half_height_m * up;
    add_quad(part, add_vertex(part, r0 - h, radial(a0)), add_vertex(part, r1 - h, radial(a1)),
             add_vertex(part, r1 + h, radial(a1)), add_vertex(part, r0 + h, radial(a0)));
    part.indices.insert(part.indices.end(), {top_centre, add_vertex(part, r0 + h, up), add_vertex(part, r1 + h, up)});
    part.indices.insert(part.indices.end(),
                        {bottom_centre, add_vertex(part, r1 - h, -up), add_vertex(part, r0 - h, -up)});
  }
  return part;
}

MeshPart capsule_mesh(float radius_m, float half_height_m, int slices, int stacks) {
  MeshPart part;
  part.name = "capsule";
  // Latitude rings from the south pole up; the equator appears twice (once per
  // hemisphere) so the cylindrical middle is a band of its own.
  std::vector<float> latitudes_rad;
  std::vector<float> offsets_m;
  for (int j = 0; j <= stacks; ++j) {
    const float lat = std::numbers::pi_v<float> * (static_cast<float>(j) / stacks - 0.5f);
    if (2 * j == stacks) {
      latitudes_rad.insert(latitudes_rad.end(), {lat, lat});
      offsets_m.insert(offsets_m.end(), {-half_height_m, half_height_m});
    } else {
      latitudes_rad.push_back(lat);
      offsets_m.push_back(lat < 0.0f ? -half_height_m : half_height_m);
    }
  }
  const auto ring_start = static_cast<std::uint32_t>(slices + 1);
  for (std::size_t j = 0; j < latitudes_rad.size(); ++j) {
    for (int i = 0; i <= slices; ++i) {
      const float lon = 2.0f * std::numbers::pi_v<float> * i / slices;
      const Eigen::Vector3f normal =
          std::cos(latitudes_rad[j]) * radial(lon) + std::sin(latitudes_rad[j]) * Eigen::Vector3f::UnitZ();
      add_vertex(part, radius_m * normal + offsets_m[j] * Eigen::Vector3f::UnitZ(), normal);
    }
  }
  for (std::uint32_t j = 0; j + 1 < latitudes_rad.size(); ++j) {
    for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(slices); ++i) {
      const std::uint32_t a = j * ring_start + i;
      const std::uint32_t b = (j + 1) * ring_start + i;
      add_quad(part, a, a + 1, b + 1, b);
    }
  }
  return part;
}

MeshPart sphere_mesh(float radius_m, int slices, int stacks) {
  MeshPart part = capsule_mesh(radius_m, 0.0f, slices, stacks);
  part.name = "sphere";
  return part;
}

MeshPart annulus_mesh(float inner_radius_m, float outer_radius_m, int slices) {
  MeshPart part;
  part.name = "annulus";
  const Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
  for (int i = 0; i <= slices; ++i) {
    const Eigen::Vector3f r = radial(2.0f * std::numbers::pi_v<float> * static_cast<float>(i) / static_cast<float>(slices));
    add_vertex(part, inner_radius_m * r, up);
    add_vertex(part, outer_radius_m * r, up);
  }
  for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(slices); ++i) add_quad(part, 2 * i, 2 * i + 1, 2 * i + 3, 2 * i + 2);
  return part;
}

}  // namespace quadsim
