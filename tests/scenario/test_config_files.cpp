// The files a scenario refers to, read through the one schema reader: controller configs,
// rule tables, references and camera presets, and their errors at file:line:column.

#include <gtest/gtest.h>
#include <algorithm>
#include <filesystem>

#include "quadsim/scenario/config/config_files.hpp"
#include "quadsim/scenario/video/camera_preset.hpp"
#include "quadsim/world/assets.hpp"
#include "scratch.hpp"

namespace quadsim {
namespace {

namespace fs = std::filesystem;

const fs::path kRules = fs::path(QUADSIM_TEST_DATA_DIR) / "rules";

template <class Load>
std::string error_of(Load&& load) {
  try {
    load();
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

using test::TempFile;

class BadRuleTable : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(BadRuleTable, MessageNamesFileLineAndColumn) {
  const FuzzyInput in = seven_term_partition(1.0, {-1.0, -2.0 / 3.0, -1.0 / 3.0, 0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0});
  const fs::path file = kRules / GetParam().first;
  EXPECT_EQ(error_of([&] { load_rule_table(file, in, in); }), file.string() + GetParam().second);
}

INSTANTIATE_TEST_SUITE_P(Files, BadRuleTable,
                         ::testing::Values(std::pair{"unknown_term.csv", ":4:1: unknown term 'PX'"},
                                           std::pair{"wrong_size.csv", ":5:1: expected 8 fields, got 7"},
                                           std::pair{"nan.csv", ":6:11: 'nan' is not a finite number"},
                                           std::pair{"missing_row.csv", ": missing row for error term 'NB'"},
                                           std::pair{"no_such_file.csv", ": rule table not found"}),
                         [](const auto& info) { return fs::path(info.param.first).stem().string(); });

TEST(FuzzyConfigFile, RuleTableErrorsPropagateWithTheirFile) {
  EXPECT_EQ(error_of([] { load_fuzzy_config(kRules / "bad_fuzzy.yaml", luukkonen2011(), 9.81); }),
            (kRules / "unknown_term.csv").string() + ":4:1: unknown term 'PX'");
}

TEST(FuzzyConfigFile, UnknownKeysAndBadValuesAreAtTheirLine) {
  const TempFile f("fuzzy.yaml", "t_norm: max\nchannels: {}\n");
  EXPECT_EQ(error_of([&] { load_fuzzy_config(f.path, luukkonen2011(), 9.81); }),
            f.path.string() + ":1:9: 't_norm' must be one of 'product', 'min', got 'max'; did you mean 'min'?");
  // The shipped config with one scale out of range (its tables named from the asset root).
  std::string shipped = test::read_file(asset_path("rules/fuzzy.yaml"));
  for (std::size_t at = shipped.find("rules: "); at != std::string::npos; at = shipped.find("rules: ", at + 1)) {
    shipped.insert(at + 7, "rules/");
  }
  shipped.replace(shipped.find("error: {scale: 5.276}"), 21, "error: {scale: -1}");
  const TempFile g("fuzzy2.yaml", shipped);
  const std::size_t line = static_cast<std::size_t>(std::count(shipped.begin(), shipped.begin() + static_cast<long>(shipped.find("scale: -1")), '\n')) + 1;
  EXPECT_EQ(error_of([&] { load_fuzzy_config(g.path, luukkonen2011(), 9.81); }),
            g.path.string() + ":" + std::to_string(line) + ":20: 'channels.x.error.scale' must be > 0 (got -1)");
}

TEST(PdDesignFile, ErrorsNameTheFileAndTheKey) {
  EXPECT_EQ(error_of([] { load_pd_design(kRules / "missing.yaml"); }),
            (kRules / "missing.yaml").string() + ": PD design not found");
  std::string loops = "loops:\n  x: {poles_rad_s: [3, 1.2], derivative_filter_rad_s: 30}\n";
  for (const char* axis : {"y", "z", "phi", "theta", "psi"}) {
    loops += std::string("  ") + axis + ": {poles_rad_s: [1, 2], derivative_filter_rad_s: 30}\n";
  }
  const TempFile f("pd.yaml", loops);
  EXPECT_EQ(error_of([&] { load_pd_design(f.path); }),
            f.path.string() + ":2:20: 'loops.x.poles_rad_s' must be [slow, fast] with slow <= fast");
  const TempFile g("pd2.yaml", "loops: {}\nlimts: {}\n");
  EXPECT_EQ(error_of([&] { load_pd_design(g.path); }),
            g.path.string() + ":2:1: unknown key 'limts' in the PD design; did you mean 'limits'?");
}

TEST(ReferenceFile, ErrorsNameSourceLineAndColumn) {
  EXPECT_EQ(error_of([] { parse_reference("type: axes\nz: {type: jump, t_s: 1}\n", "scenario.yaml"); }),
            "scenario.yaml:2:11: 'z.type' must be one of 'step', 'sine', 'ramp', got 'jump'; did you mean 'ramp'?");
  EXPECT_EQ(error_of([] { parse_reference("type: circle\nradius_m: 2\n", "c.yaml"); }),
            "c.yaml:1:1: missing key 'center_W_m'");
  EXPECT_EQ(
      error_of([] { parse_reference("type: axes\nz: {type: ramp, t_start_s: 2, t_end_s: 1, final: 1}\n", "r.yaml"); }),
      "r.yaml:2:40: 'z.t_end_s' must be > 2 (got 1)");
}

TEST(CameraPreset, EveryShippedPresetLoads) {
  int presets = 0;
  for (const auto& entry : fs::directory_iterator(asset_path("cameras"))) {
    const CameraSpec spec = load_camera_preset(entry.path());
    EXPECT_GT(spec.intrinsics.width_px, 0) << entry.path();
    ++presets;
  }
  EXPECT_GE(presets, 5);
  const CameraSpec chase = load_camera_preset(asset_path("cameras/chase_720p.yaml"));
  ASSERT_TRUE(std::holds_alternative<ChaseRig>(chase.rig));
  EXPECT_EQ(chase.intrinsics.width_px, 1280);
  EXPECT_DOUBLE_EQ(std::get<ChaseRig>(chase.rig).distance_m, 2.2);
  const CameraSpec corner = load_camera_preset(asset_path("cameras/fixed_corner_720p.yaml"));
  ASSERT_TRUE(std::holds_alternative<LookAtRig>(corner.rig));
  EXPECT_EQ(std::get<LookAtRig>(corner.rig).eye_W, Eigen::Vector3d(-5.0, -5.0, 3.0));
}

TEST(CameraPreset, UnknownKeysAndBadValuesAreAtTheirLine) {
  const TempFile f("camera.yaml", "rig: orbit\nradius_m: 3\ndistance_m: 2\n");
  EXPECT_EQ(error_of([&] { load_camera_preset(f.path); }),
            f.path.string() + ":3:1: unknown key 'distance_m' in the camera preset; did you mean 'near_m'?");
  const TempFile g("camera2.yaml", "width_px: 12.5\n");
  EXPECT_EQ(error_of([&] { load_camera_preset(g.path); }),
            g.path.string() + ":1:11: 'width_px' must be an integer, got '12.5'");
  const TempFile h("camera3.yaml", "rig: dolly\n");
  EXPECT_EQ(error_of([&] { load_camera_preset(h.path); }),
            h.path.string() +
                ":1:6: 'rig' must be one of 'chase', 'look_at', 'orbit', 'top_down', 'onboard', got 'dolly'; did you "
                "mean 'chase'?");
}

}  // namespace
}  // namespace quadsim
