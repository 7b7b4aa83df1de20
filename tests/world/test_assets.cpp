// The asset root is found at run time, and output files appear whole or not at all.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "quadsim/world/assets.hpp"
#include "quadsim/world/output_file.hpp"

namespace quadsim {
namespace {

namespace fs = std::filesystem;

TEST(AssetRoot, IsFoundBesideTheProgramAndCanBeSetButOnlyToAnAssetFolder) {
  const fs::path root = asset_root();
  EXPECT_TRUE(fs::is_regular_file(root / "meshes/quadcopter.glb")) << root;
  EXPECT_EQ(asset_path("rules/pd.yaml"), root / "rules/pd.yaml");
  try {
    set_asset_root("/proc");
    FAIL() << "/proc is no asset folder";
  } catch (const AssetError& e) {
    EXPECT_EQ(std::string(e.what()), "not a quadsim asset folder (no meshes/quadcopter.glb): /proc");
  }
  EXPECT_EQ(asset_root(), root) << "a refused root changes nothing";
  const fs::path copy = fs::temp_directory_path() / ("quadsim_assets_" + std::to_string(getpid()));
  fs::create_directories(copy / "meshes");
  fs::copy_file(root / "meshes/quadcopter.glb", copy / "meshes/quadcopter.glb");
  set_asset_root(copy);
  EXPECT_EQ(asset_path("x"), copy / "x");
  set_asset_root(root);
  fs::remove_all(copy);
}

TEST(PendingFile, AppearsOnlyWhenCommitted) {
  const fs::path dir = fs::temp_directory_path() / ("quadsim_pending_" + std::to_string(getpid()));
  create_output_directory(dir / "a" / "b");
  const fs::path file = dir / "a" / "b" / "out.txt";
  {
    PendingFile pending(file);
    std::ofstream(pending.temp_path()) << "half";
    EXPECT_FALSE(fs::exists(file));
  }
  EXPECT_FALSE(fs::exists(file)) << "an uncommitted file is discarded";
  EXPECT_TRUE(fs::is_empty(dir / "a" / "b"));
  PendingFile pending(file);
  std::ofstream(pending.temp_path()) << "whole";
  pending.commit();
  EXPECT_TRUE(fs::exists(file));
  fs::remove_all(dir);
}

TEST(PendingFile, UnwritablePlacesAreOutputErrorsNamingThem) {
  EXPECT_THROW(PendingFile("/nonexistent_quadsim_dir/out.txt"), OutputError);
  try {
    create_output_directory("/proc/quadsim_cannot");
    FAIL();
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/quadsim_cannot"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace quadsim
