#include "quadsim/world/mesh.hpp"

#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <fstream>
#include <list>
#include <mutex>
#include <sstream>

namespace quadsim {
namespace {

namespace fs = std::filesystem;

// Triangulate so every part is a triangle list; GenNormals only fills in meshes that have
// no normals (flat, which suits the faceted obstacles), and runs before JoinIdenticalVertices
// so flat-shaded corners stay split. SortByPType lets us skip point and line primitives.
// Deliberately no PreTransformVertices: it would merge nodes and lose the part names that
// the renderer (spinning rotors) and the collision compound rely on.
constexpr unsigned kPostProcessFlags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenNormals |
                                       aiProcess_SortByPType | aiProcess_ValidateDataStructure;

// Assimp opens files through its own IO layer and reports a missing or unreadable file
// as a generic parse failure, so these cases are told apart before it runs.
void check_readable(const fs::path& file) {
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);
  if (!fs::exists(status)) {
    throw MeshError(file, "mesh file not found: " + file.string());
  }
  if (!fs::is_regular_file(status) || !std::ifstream(file, std::ios::binary).good()) {
    throw MeshError(file, "mesh file not readable: " + file.string());
  }
}

Eigen::Matrix4f to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4f out;
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return out;
}

void read_material(const aiMaterial& material, MeshPart& part) {
  aiColor4D colour;
  // glTF carries its colour as the PBR base colour; OBJ/STL as the diffuse colour.
  if (material.Get(AI_MATKEY_BASE_COLOR, colour) == AI_SUCCESS ||
      material.Get(AI_MATKEY_COLOR_DIFFUSE, colour) == AI_SUCCESS) {
    part.rgb = {colour.r, colour.g, colour.b};
    part.alpha = colour.a;
  }
  float opacity = 1.0f;
  if (material.Get(AI_MATKEY_OPACITY, opacity) == AI_SUCCESS) {
    part.alpha = std::min(part.alpha, opacity);
  }
}

// Copies one assimp mesh, transformed into the root frame by `node_to_root` and scaled.
MeshPart make_part(const aiScene& scene, const aiMesh& mesh, const Eigen::Matrix4f& node_to_root, float scale) {
  MeshPart part;
  const Eigen::Matrix3f linear = node_to_root.topLeftCorner<3, 3>();
  // Normals transform by the inverse transpose, so non-uniform node scales keep them normal.
  const Eigen::Matrix3f normal_map = linear.inverse().transpose();
  const Eigen::Vector3f translation = node_to_root.topRightCorner<3, 1>();
  part.positions_m.reserve(mesh.mNumVertices);
  part.normals.reserve(mesh.mNumVertices);
  for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
    const aiVector3D& p = mesh.mVertices[i];
    part.positions_m.push_back(scale * (linear * Eigen::Vector3f(p.x, p.y, p.z) + translation));
    const aiVector3D& n = mesh.mNormals[i];
    part.normals.push_back((normal_map * Eigen::Vector3f(n.x, n.y, n.z)).normalized());
  }
  // A mirroring node transform turns counter-clockwise faces clockwise; swap two corners back.
  const bool mirrored = linear.determinant() < 0.0f;
  part.indices.reserve(3 * mesh.mNumFaces);
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    if (face.mNumIndices != 3) {
      continue;  // points and lines left over after triangulation
    }
    part.indices.insert(part.indices.end(),
                        {face.mIndices[0], face.mIndices[mirrored ? 2 : 1], face.mIndices[mirrored ? 1 : 2]});
  }
  read_material(*scene.mMaterials[mesh.mMaterialIndex], part);
  return part;
}

// Node name, else mesh name, else `unnamed` (STL has no names at all); the k-th extra mesh
// of one node gets "#k" so that every part of a well-named file has a distinct name.
std::string part_name(const aiNode& node, const aiMesh& mesh, unsigned k, const std::string& unnamed) {
  const std::string base = node.mName.length > 0   ? node.mName.C_Str()
                           : mesh.mName.length > 0 ? mesh.mName.C_Str()
                                                   : unnamed;
  return k == 0 ? base : base + "#" + std::to_string(k);
}

struct PartCollector {
  const aiScene& scene;
  float scale;
  std::string unnamed;  // name for parts the file leaves unnamed: the file's stem
  std::vector<MeshPart> parts;

  void collect(const aiNode& node, const Eigen::Matrix4f& parent_to_root) {
    const Eigen::Matrix4f node_to_root = parent_to_root * to_eigen(node.mTransformation);
    for (unsigned k = 0; k < node.mNumMeshes; ++k) {
      const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
      if ((mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0 || mesh.mNumVertices == 0) {
        continue;
      }
      MeshPart part = make_part(scene, mesh, node_to_root, scale);
      part.name = part_name(node, mesh, k, unnamed);
      parts.push_back(std::move(part));
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c) {
      collect(*node.mChildren[c], node_to_root);
    }
  }
};

std::size_t vertex_count(const aiScene& scene) {
  std::size_t count = 0;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    count += scene.mMeshes[m]->mNumVertices;
  }
  return count;
}

Eigen::AlignedBox3f bounds_of(const std::vector<MeshPart>& parts) {
  Eigen::AlignedBox3f box;  // starts empty
  for (const MeshPart& part : parts) {
    for (const Eigen::Vector3f& p : part.positions_m) {
      box.extend(p);
    }
  }
  return box;
}

}  // namespace

MeshAsset load_mesh(const fs::path& file, float scale) {
  check_readable(file);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(file.string(), 0);
  if (scene == nullptr) {
    throw MeshError(file, "cannot parse mesh " + file.string() + ": " + importer.GetErrorString());
  }
  // Checked before post-processing, whose validation step would report an empty file as a
  // parse failure ("aiScene::mNumMeshes is 0") instead of naming the real problem.
  if (vertex_count(*scene) == 0) {
    throw MeshError(file, "mesh " + file.string() + " has no vertices");
  }
  scene = importer.ApplyPostProcessing(kPostProcessFlags);
  if (scene == nullptr) {
    throw MeshError(file, "cannot parse mesh " + file.string() + ": " + importer.GetErrorString());
  }
  PartCollector collector{.scene = *scene, .scale = scale, .unnamed = file.stem().string(), .parts = {}};
  collector.collect(*scene->mRootNode, Eigen::Matrix4f::Identity());
  MeshAsset asset{.source = file, .parts = std::move(collector.parts), .bounds_m = {}};
  if (asset.parts.empty()) {  // vertices, but only as points or lines
    throw MeshError(file, "mesh " + file.string() + " has no triangles");
  }
  asset.bounds_m = bounds_of(asset.parts);
  if (!asset.bounds_m.min().allFinite() || !asset.bounds_m.max().allFinite()) {
    std::ostringstream what;
    what << "mesh " << file.string() << " has coordinates that are not finite at scale " << scale;
    throw MeshError(file, what.str());
  }
  return asset;
}

const MeshPart* find_part(const MeshAsset& asset, std::string_view name) {
  const auto it =
      std::find_if(asset.parts.begin(), asset.parts.end(), [name](const MeshPart& part) { return part.name == name; });
  return it == asset.parts.end() ? nullptr : &*it;
}

namespace {

// What identifies one loaded mesh: the file as it is now, and the scale.
struct MeshKey {
  fs::path file;
  float scale;
  std::uintmax_t size_bytes;
  fs::file_time_type modified;
  bool operator==(const MeshKey&) const = default;
};

constexpr std::size_t kCachedMeshes = 32;

std::mutex g_cache_mutex;
std::list<std::pair<MeshKey, std::shared_ptr<const MeshAsset>>> g_cache;  // most recent first

}  // namespace

std::shared_ptr<const MeshAsset> load_mesh_shared(const fs::path& file, float scale) {
  check_readable(file);
  std::error_code ec;
  const MeshKey key{fs::absolute(file, ec).lexically_normal(), scale, fs::file_size(file, ec),
                    fs::last_write_time(file, ec)};
  {
    const std::lock_guard lock(g_cache_mutex);
    for (auto it = g_cache.begin(); it != g_cache.end(); ++it) {
      if (!(it->first == key)) continue;
      g_cache.splice(g_cache.begin(), g_cache, it);
      return it->second;
    }
  }
  auto mesh = std::make_shared<const MeshAsset>(load_mesh(file, scale));
  const std::lock_guard lock(g_cache_mutex);
  g_cache.emplace_front(key, mesh);
  if (g_cache.size() > kCachedMeshes) g_cache.pop_back();
  return mesh;
}

}  // namespace quadsim
