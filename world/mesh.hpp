#pragma once
// Triangle meshes loaded through assimp, for both physics (engine/) and rendering
// (render/). This is the only place assimp touches meshes, and it exposes no assimp or
// Bullet types: parts are plain arrays in the file's own frame and units (metres).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace quadsim {

// One named, single-material piece of a mesh file: an OBJ `o` object, or a glTF node's
// mesh. Node transforms are already applied, so all parts share the file's root frame.
struct MeshPart {
  std::string name;                          // node name (OBJ object name); see load_mesh
  std::vector<Eigen::Vector3f> positions_m;  // vertex positions [m]
  std::vector<Eigen::Vector3f> normals;      // unit vertex normals, one per position [-]
  std::vector<std::uint32_t> indices;        // triangle list, in the file's winding
  Eigen::Vector3f rgb{0.7f, 0.7f, 0.7f};     // diffuse / base colour, linear 0..1 [-]
  float alpha = 1.0f;                        // opacity, 1 is opaque [-]
};

struct MeshAsset {
  std::filesystem::path source;  // the file it was loaded from
  std::vector<MeshPart> parts;   // in node traversal order (file order for OBJ)
  Eigen::AlignedBox3f bounds_m;  // axis-aligned box around every part's positions [m]
};

// Every load failure; the message names the file, and file() is it.
class MeshError : public std::runtime_error {
 public:
  MeshError(std::filesystem::path file, const std::string& message)
      : std::runtime_error(message), file_(std::move(file)) {}
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
};

// Loads every triangle of `file`, with node transforms applied and positions multiplied
// by `scale` (e.g. 0.001 for a file in millimetres). Faces are triangulated, identical
// vertices joined, and normals generated where the file has none. Points and lines are
// dropped. Each node's mesh becomes one part named after the node, else the mesh, else
// the file's stem (STL has no names); a node holding several meshes (one per material)
// gives parts "name", "name#1", "name#2", ...
//
// Throws MeshError with exactly one of:
//   "mesh file not found: <file>"
//   "mesh file not readable: <file>"         (no permission, or not a regular file)
//   "cannot parse mesh <file>: <assimp's message>"
//   "mesh <file> has no vertices"
//   "mesh <file> has no triangles"               (only points or lines)
//   "mesh <file> has coordinates that are not finite at scale <scale>"
MeshAsset load_mesh(const std::filesystem::path& file, float scale = 1.0f);

// load_mesh, shared: a file already loaded at this scale and unchanged since (same size
// and modification time) is not read again. Thread-safe; keeps the most recently used
// few dozen meshes. The same errors as load_mesh.
std::shared_ptr<const MeshAsset> load_mesh_shared(const std::filesystem::path& file, float scale = 1.0f);

// The part called `name`, or nullptr.
const MeshPart* find_part(const MeshAsset& asset, std::string_view name);

}  // namespace quadsim
