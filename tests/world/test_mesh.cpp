// Mesh loading: the committed assets have the geometry assets/meshes/README.md documents,
// and every bad input fails with a message naming the file.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "quadsim/world/mesh.hpp"
#include "quadsim/world/scene.hpp"

namespace quadsim {
namespace {

namespace fs = std::filesystem;

// The vehicle's documented geometry [m] (assets/meshes/README.md, apps/make_meshes.py).
constexpr float kArmLength_m = 0.225f;
constexpr float kRotorCentreZ_m = 0.035f;
constexpr float kRotorRadius_m = 0.12f;
constexpr float kLegLowestZ_m = -0.080f;
constexpr float kCoordinateTol_m = 1e-5f;  // the OBJ stores 6 decimals

fs::path bad_mesh(const std::string& name) { return fs::path(QUADSIM_TEST_DATA_DIR) / "meshes" / name; }

Eigen::Vector3f centroid(const MeshPart& part) {
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  for (const Eigen::Vector3f& p : part.positions_m) {
    sum += p;
  }
  return sum / static_cast<float>(part.positions_m.size());
}

Eigen::AlignedBox3f bounds(const MeshPart& part) {
  Eigen::AlignedBox3f box;
  for (const Eigen::Vector3f& p : part.positions_m) {
    box.extend(p);
  }
  return box;
}

// Rotor i's centre in the body frame, from docs/conventions.md's rotor table.
Eigen::Vector3f rotor_centre(int i) {
  const std::array<Eigen::Vector3f, 4> direction = {Eigen::Vector3f::UnitX(), -Eigen::Vector3f::UnitY(),
                                                    -Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitY()};
  return kArmLength_m * direction.at(static_cast<std::size_t>(i - 1)) + kRotorCentreZ_m * Eigen::Vector3f::UnitZ();
}

// Largest distance of any vertex outside any triangle's plane; 0 for a convex, outward-wound part.
float max_outside_distance_m(const MeshPart& part) {
  float worst = 0.0f;
  for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3) {
    const Eigen::Vector3f& a = part.positions_m[part.indices[t]];
    const Eigen::Vector3f n =
        (part.positions_m[part.indices[t + 1]] - a).cross(part.positions_m[part.indices[t + 2]] - a).normalized();
    for (const Eigen::Vector3f& p : part.positions_m) {
      worst = std::max(worst, n.dot(p - a));
    }
  }
  return worst;
}

void expect_box_near(const Eigen::AlignedBox3f& box, const Eigen::Vector3f& min_m, const Eigen::Vector3f& max_m,
                     float tol_m) {
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR(box.min()[axis], min_m[axis], tol_m) << "axis " << axis;
    EXPECT_NEAR(box.max()[axis], max_m[axis], tol_m) << "axis " << axis;
  }
}

std::string error_of(const fs::path& file) {
  try {
    load_mesh(file);
  } catch (const MeshError& e) {
    return e.what();
  }
  return "no error";
}

class MeshQuadcopter : public testing::Test {
 protected:
  // Loaded once: every test reads the same, immutable asset.
  static void SetUpTestSuite() { vehicle_ = std::make_unique<MeshAsset>(load_mesh(VehicleDesc{}.mesh_file)); }
  static void TearDownTestSuite() { vehicle_.reset(); }
  static const MeshPart& part(const std::string& name) {
    const MeshPart* found = find_part(*vehicle_, name);
    if (found == nullptr) {
      throw std::runtime_error("no part " + name);
    }
    return *found;
  }
  static inline std::unique_ptr<MeshAsset> vehicle_;
};

TEST_F(MeshQuadcopter, HasTheSeventeenNamedPartsInFileOrder) {
  std::vector<std::string> expected = {"hub"};
  for (const char* kind : {"arm_", "motor_", "rotor_", "leg_"}) {
    for (int i = 1; i <= 4; ++i) {
      expected.push_back(kind + std::to_string(i));
    }
  }
  std::vector<std::string> names;
  for (const MeshPart& p : vehicle_->parts) {
    names.push_back(p.name);
  }
  EXPECT_EQ(names, expected);
  EXPECT_EQ(find_part(*vehicle_, "propeller"), nullptr);
}

TEST_F(MeshQuadcopter, EveryPartHasUnitNormalsAndTriangles) {
  std::size_t triangles = 0;
  for (const MeshPart& p : vehicle_->parts) {
    ASSERT_EQ(p.normals.size(), p.positions_m.size()) << p.name;
    ASSERT_EQ(p.indices.size() % 3, 0u) << p.name;
    ASSERT_GE(p.indices.size(), 12u * 3u) << p.name;  // at least a box
    for (const Eigen::Vector3f& n : p.normals) {
      EXPECT_NEAR(n.norm(), 1.0f, 1e-5f) << p.name;
    }
    for (std::uint32_t index : p.indices) {
      ASSERT_LT(index, p.positions_m.size()) << p.name;
    }
    triangles += p.indices.size() / 3;
  }
  EXPECT_LT(triangles, 5000u);
}

TEST_F(MeshQuadcopter, EveryPartIsConvexAndWoundOutward) {
  for (const MeshPart& p : vehicle_->parts) {
    EXPECT_LT(max_outside_distance_m(p), kCoordinateTol_m) << p.name;
  }
}

TEST_F(MeshQuadcopter, RotorDiscsAreCentredOnTheRotorAxesWithTheirRadius) {
  for (int i = 1; i <= 4; ++i) {
    const MeshPart& rotor = part("rotor_" + std::to_string(i));
    const Eigen::Vector3f centre = rotor_centre(i);
    EXPECT_LT((centroid(rotor) - centre).norm(), 1e-3f) << rotor.name;
    float radius_m = 0.0f;
    for (const Eigen::Vector3f& p : rotor.positions_m) {
      radius_m = std::max(radius_m, (p - centre).head<2>().norm());
    }
    EXPECT_NEAR(radius_m, kRotorRadius_m, 0.005f) << rotor.name;
    EXPECT_NEAR(bounds(rotor).sizes().z(), 0.006f, kCoordinateTol_m) << rotor.name;
  }
}

TEST_F(MeshQuadcopter, MotorsAndArmsReachTheRotorAxes) {
  for (int i = 1; i <= 4; ++i) {
    const Eigen::Vector2f axis = rotor_centre(i).head<2>();
    const MeshPart& motor = part("motor_" + std::to_string(i));
    EXPECT_LT((centroid(motor).head<2>() - axis).norm(), 1e-4f) << motor.name;
    EXPECT_LT(bounds(motor).max().z(), kRotorCentreZ_m - 0.003f) << "motor must sit below its rotor";
    const Eigen::AlignedBox3f arm = bounds(part("arm_" + std::to_string(i)));
    EXPECT_NEAR(arm.center().head<2>().dot(axis.normalized()), (0.05f + kArmLength_m) / 2.0f, kCoordinateTol_m);
  }
}

TEST_F(MeshQuadcopter, HubIsCentredOnTheCentreOfMass) {
  expect_box_near(bounds(part("hub")), {-0.05f, -0.05f, -0.02f}, {0.05f, 0.05f, 0.02f}, kCoordinateTol_m);
}

TEST_F(MeshQuadcopter, LegsAreTheLowestPointAtTheDocumentedHeight) {
  for (int i = 1; i <= 4; ++i) {
    EXPECT_NEAR(bounds(part("leg_" + std::to_string(i))).min().z(), kLegLowestZ_m, kCoordinateTol_m) << i;
  }
  EXPECT_NEAR(vehicle_->bounds_m.min().z(), kLegLowestZ_m, kCoordinateTol_m);
  // Rotor discs span +-(l + r) in x and y.
  EXPECT_NEAR(vehicle_->bounds_m.max().x(), kArmLength_m + kRotorRadius_m, kCoordinateTol_m);
  EXPECT_NEAR(vehicle_->bounds_m.min().y(), -(kArmLength_m + kRotorRadius_m), kCoordinateTol_m);
}

TEST_F(MeshQuadcopter, FrontRotorIsRedAndRotorsAreTranslucent) {
  const MeshPart& front = part("rotor_1");
  EXPECT_GT(front.rgb.x(), 0.5f);
  EXPECT_LT(front.rgb.y(), 0.2f);
  for (int i = 1; i <= 4; ++i) {
    EXPECT_LT(part("rotor_" + std::to_string(i)).alpha, 1.0f) << i;
  }
  EXPECT_FLOAT_EQ(part("hub").alpha, 1.0f);
  EXPECT_NEAR(part("motor_1").rgb.x(), 0.75f, 1e-6f);
}

// The default vehicle is binary glTF; the OBJ copy must load to the same parts: names,
// order, materials, triangle counts and vertex positions.
TEST_F(MeshQuadcopter, IsTheGlbAndTheObjCopyLoadsToTheSameParts) {
  EXPECT_EQ(VehicleDesc{}.mesh_file, asset_path("meshes/quadcopter.glb"));
  const MeshAsset obj = load_mesh(asset_path("meshes/quadcopter.obj"));
  ASSERT_EQ(obj.parts.size(), vehicle_->parts.size());
  const auto sorted_positions = [](const MeshPart& p) {
    std::vector<std::array<float, 3>> out;
    for (const Eigen::Vector3f& v : p.positions_m) out.push_back({v.x(), v.y(), v.z()});
    std::sort(out.begin(), out.end());
    return out;
  };
  for (std::size_t i = 0; i < obj.parts.size(); ++i) {
    const MeshPart& a = vehicle_->parts[i];
    const MeshPart& b = obj.parts[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.indices.size(), b.indices.size()) << a.name;
    EXPECT_TRUE(a.rgb.isApprox(b.rgb, 1e-6f)) << a.name;
    EXPECT_FLOAT_EQ(a.alpha, b.alpha) << a.name;
    const auto pa = sorted_positions(a), pb = sorted_positions(b);
    ASSERT_EQ(pa.size(), pb.size()) << a.name;
    for (std::size_t k = 0; k < pa.size(); ++k) {
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(pa[k][c], pb[k][c], 1e-6f) << a.name;
    }
  }
}

TEST(MeshObstacles, ArchStlLoadsWithItsBoundingBox) {
  const MeshAsset arch = load_mesh(asset_path("meshes/arch.stl"));
  ASSERT_EQ(arch.parts.size(), 1u);
  EXPECT_EQ(arch.parts[0].name, "arch") << "STL has no names, so the part takes the file's stem";
  EXPECT_GT(arch.parts[0].positions_m.size(), 0u);
  EXPECT_EQ(arch.parts[0].indices.size(), 132u * 3u);
  expect_box_near(arch.bounds_m, {-1.0f, -0.1f, 0.0f}, {1.0f, 0.1f, 1.0f}, 1e-5f);
}

TEST(MeshObstacles, PillarGlbIsRotatedZUpAndGetsGeneratedNormals) {
  const MeshAsset pillar = load_mesh(asset_path("meshes/pillar.glb"));
  ASSERT_EQ(pillar.parts.size(), 1u);
  const MeshPart& p = pillar.parts[0];
  EXPECT_EQ(p.name, "pillar");
  EXPECT_EQ(p.indices.size(), 20u * 3u);  // 12 side + 4 top + 4 bottom triangles
  ASSERT_EQ(p.normals.size(), p.positions_m.size());
  for (const Eigen::Vector3f& n : p.normals) {
    EXPECT_NEAR(n.norm(), 1.0f, 1e-5f);
  }
  const float half_flat_m = 0.1f * std::sqrt(3.0f) / 2.0f;
  expect_box_near(pillar.bounds_m, {-0.1f, -half_flat_m, 0.0f}, {0.1f, half_flat_m, 2.0f}, 1e-5f);
  EXPECT_LT(max_outside_distance_m(p), 1e-5f);
}

TEST(MeshObstacles, RockGltfWithEmbeddedBufferLoads) {
  const MeshAsset rock = load_mesh(asset_path("meshes/rock.gltf"));
  ASSERT_EQ(rock.parts.size(), 1u);
  EXPECT_EQ(rock.parts[0].indices.size(), 20u * 3u);
  expect_box_near(rock.bounds_m, {-0.4f, -0.3f, 0.0f}, {0.4f, 0.3f, 0.5f}, 1e-5f);
  EXPECT_LT(max_outside_distance_m(rock.parts[0]), 1e-5f);
}

TEST(MeshObstacles, ScaleMultipliesPositions) {
  const MeshAsset half = load_mesh(asset_path("meshes/pillar.glb"), 0.5f);
  EXPECT_NEAR(half.bounds_m.max().z(), 1.0f, 1e-5f);
  EXPECT_NEAR(half.bounds_m.max().x(), 0.05f, 1e-6f);
}

TEST(MeshNames, ObjectWithTwoMaterialsGivesNumberedParts) {
  const fs::path dir = fs::temp_directory_path() / ("quadsim_mesh_names_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "two.mtl") << "newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 1\n";
  std::ofstream(dir / "two.obj") << "mtllib two.mtl\no tile\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                    "usemtl red\nf 1 2 3\nusemtl blue\nf 1 3 4\n";
  const MeshAsset asset = load_mesh(dir / "two.obj");
  fs::remove_all(dir);
  ASSERT_EQ(asset.parts.size(), 2u);
  EXPECT_EQ(asset.parts[0].name, "tile");
  EXPECT_EQ(asset.parts[1].name, "tile#1");
  EXPECT_EQ(asset.parts[0].rgb, Eigen::Vector3f(1, 0, 0));
  EXPECT_EQ(asset.parts[1].rgb, Eigen::Vector3f(0, 0, 1));
}

TEST(MeshCache, ASharedMeshIsReadOnceAndAgainWhenTheFileChanges) {
  const fs::path copy = fs::temp_directory_path() / ("quadsim_cache_" + std::to_string(getpid()) + ".stl");
  fs::copy_file(asset_path("meshes/arch.stl"), copy, fs::copy_options::overwrite_existing);
  const std::shared_ptr<const MeshAsset> first = load_mesh_shared(copy);
  EXPECT_EQ(load_mesh_shared(copy), first) << "the same file, unchanged: not read again";
  EXPECT_NE(load_mesh_shared(copy, 2.0f), first) << "another scale is another mesh";
  EXPECT_NEAR(load_mesh_shared(copy, 2.0f)->bounds_m.max().z(), 2.0f * first->bounds_m.max().z(), 1e-5f);
  fs::last_write_time(copy, fs::last_write_time(copy) + std::chrono::seconds(5));
  EXPECT_NE(load_mesh_shared(copy), first) << "a changed file is read again";
  fs::remove(copy);
  EXPECT_THROW(load_mesh_shared(copy), MeshError) << "and a removed one fails as load_mesh does";
}

TEST(MeshErrors, TheErrorCarriesTheFile) {
  const fs::path missing = bad_mesh("does_not_exist.obj");
  try {
    load_mesh(missing);
    FAIL();
  } catch (const MeshError& e) {
    EXPECT_EQ(e.file(), missing);
  }
}

TEST(MeshErrors, AScaleThatOverflowsIsRefused) {
  EXPECT_THROW(load_mesh(asset_path("meshes/arch.stl"), std::numeric_limits<float>::infinity()), MeshError);
}

TEST(MeshErrors, MissingFileIsNamed) {
  const fs::path missing = bad_mesh("does_not_exist.obj");
  EXPECT_EQ(error_of(missing), "mesh file not found: " + missing.string());
}

TEST(MeshErrors, DirectoryIsNotReadable) {
  const fs::path directory = bad_mesh("");
  EXPECT_EQ(error_of(directory), "mesh file not readable: " + directory.string());
}

TEST(MeshErrors, FileWithoutPermissionIsNotReadable) {
  if (geteuid() == 0) {
    GTEST_SKIP() << "running as root, which reads files whatever their mode; DirectoryIsNotReadable covers the path";
  }
  const fs::path file = fs::temp_directory_path() / ("quadsim_unreadable_" + std::to_string(getpid()) + ".obj");
  std::ofstream(file) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  ASSERT_EQ(chmod(file.c_str(), 0), 0);
  const std::string error = error_of(file);
  fs::remove(file);
  EXPECT_EQ(error, "mesh file not readable: " + file.string());
}

TEST(MeshErrors, EmptyObjHasNoVertices) {
  const fs::path file = bad_mesh("empty.obj");
  EXPECT_EQ(error_of(file), "mesh " + file.string() + " has no vertices");
}

TEST(MeshErrors, GltfWithoutMeshesHasNoVertices) {
  const fs::path file = bad_mesh("no_vertices.gltf");
  EXPECT_EQ(error_of(file), "mesh " + file.string() + " has no vertices");
}

TEST(MeshErrors, CorruptStlCannotBeParsed) {
  const fs::path file = bad_mesh("corrupt.stl");
  const std::string prefix = "cannot parse mesh " + file.string() + ": ";
  const std::string error = error_of(file);
  EXPECT_EQ(error.substr(0, prefix.size()), prefix) << error;
  EXPECT_GT(error.size(), prefix.size()) << "assimp's reason is missing";
}

}  // namespace
}  // namespace quadsim
