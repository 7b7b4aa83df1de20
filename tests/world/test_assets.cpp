// The asset root is found at run time, every relative path is found by one rule, output
// files appear whole or not at all, and outputs that would not fit are refused up front.

#include <gtest/gtest.h>
#include <sys/resource.h>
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

// The rule's order: relative to the anchor (the current directory by default) first, then
// under the asset root; absolute paths as they are; a miss names both places.
TEST(FindFile, LooksRelativeToTheAnchorFirstThenUnderTheAssetRoot) {
  const fs::path dir = fs::temp_directory_path() / ("quadsim_find_" + std::to_string(getpid()));
  fs::create_directories(dir / "rules");
  std::ofstream(dir / "rules/pd.yaml") << "# a copy of my own\n";
  const fs::path cwd = fs::current_path();
  fs::current_path(dir);
  const FoundFile mine = find_file("rules/pd.yaml");  // the current directory has one: it wins
  const FoundFile shipped = find_file("rules/fuzzy.yaml");  // it has none: the asset root's
  const FoundFile neither = find_file("rules/none.yaml");
  fs::current_path(cwd);
  EXPECT_TRUE(mine.found);
  EXPECT_EQ(mine.file, fs::path("rules/pd.yaml"));
  EXPECT_EQ(mine.looked, (std::vector<fs::path>{"rules/pd.yaml", asset_root() / "rules/pd.yaml"}));
  EXPECT_TRUE(shipped.found);
  EXPECT_EQ(shipped.file, asset_root() / "rules/fuzzy.yaml");
  EXPECT_FALSE(neither.found);
  EXPECT_EQ(neither.places(), "looked for rules/none.yaml, then " + (asset_root() / "rules/none.yaml").string());
  // Anchored at a file's folder, as a path written in a scenario is.
  EXPECT_EQ(find_file("rules/pd.yaml", dir).file, dir / "rules/pd.yaml");
  EXPECT_EQ(find_file("rules/fuzzy.yaml", dir).file, asset_root() / "rules/fuzzy.yaml");
  const FoundFile absolute = find_file(dir / "rules/none.yaml");
  EXPECT_EQ(absolute.looked, std::vector<fs::path>{dir / "rules/none.yaml"}) << "an absolute path is only itself";
  fs::remove_all(dir);
}

TEST(OutputSpace, BytesReadInDecimalUnits) {
  EXPECT_EQ(format_bytes(0), "0 B");
  EXPECT_EQ(format_bytes(999), "999 B");
  EXPECT_EQ(format_bytes(6000600), "6 MB");
  EXPECT_EQ(format_bytes(1048576), "1.05 MB");
  EXPECT_EQ(format_bytes(600000000000600), "600 TB");
  EXPECT_EQ(format_bytes(UINTMAX_MAX), "18.4 EB");
}

// Beyond the free space (no file system has 18 EB) and beyond RLIMIT_FSIZE, with the
// estimate in the message; a file that fits passes.
TEST(OutputSpace, OutputsThatWouldNotFitAreRefusedWithTheirEstimate) {
  const fs::path dir = fs::temp_directory_path() / ("quadsim_space_" + std::to_string(getpid()));
  const PlannedOutput small{dir / "a.csv", 1000, "10 rows of ~100 B"};
  EXPECT_NO_THROW(require_output_space(std::vector<PlannedOutput>{small}));
  PlannedOutput many{dir / "k/telemetry.csv", UINTMAX_MAX / 2, "huge", 3};  // saturates, never wraps
  try {
    require_output_space(std::vector<PlannedOutput>{small, many});
    FAIL() << "18 EB fit";
  } catch (const OutputError& e) {
    const std::string prefix = "the outputs would take about 18.4 EB (" + dir.string() + "/a.csv: 1 kB (10 rows of ~100 B), 3 files like " +
                               dir.string() + "/k/telemetry.csv: 18.4 EB (huge)), but " +
                               fs::temp_directory_path().string() + " has ";
    EXPECT_EQ(std::string(e.what()).substr(0, prefix.size()), prefix) << e.what();
  }
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  rlimit limited = saved;
  limited.rlim_cur = 500;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &limited), 0);
  std::string message;
  try {
    require_output_space(std::vector<PlannedOutput>{small});
  } catch (const OutputError& e) {
    message = e.what();
  }
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &saved), 0);
  EXPECT_EQ(message, "cannot write " + dir.string() +
                         "/a.csv: 1 kB (10 rows of ~100 B): beyond this process's file-size limit of 500 B (ulimit -f)");
}

}  // namespace
}  // namespace quadsim
