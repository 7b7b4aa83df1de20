// Exported inputs replay the flight: the rotor speeds every motor reached, as a CSV table
// or as a scenario file with open-loop controllers on ideal motors, flown again give the
// closed-loop flight's positions within 1e-9 m, on both backends.

#include <gtest/gtest.h>

#include "quadsim/scenario/config/config_files.hpp"
#include "quadsim/scenario/run/input_export.hpp"
#include "quadsim/scenario/run/run.hpp"
#include "quadsim/world/assets.hpp"
#include "scratch.hpp"

namespace quadsim {
namespace {

namespace fs = std::filesystem;

std::vector<LogRow> flown(const Scenario& s, InputExporter* exporter = nullptr) {
  RowBuffer rows;
  RunRequest request;
  request.row_sinks = {&rows};
  if (exporter) request.observers = {exporter};
  run_scenario(s, request);
  if (exporter) exporter->finish();
  const auto log = rows.rows(0);
  return {log.begin(), log.end()};
}

double max_position_gap_m(const std::vector<LogRow>& a, const std::vector<LogRow>& b) {
  EXPECT_EQ(a.size(), b.size());
  double gap = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    EXPECT_EQ(a[i].t_s, b[i].t_s);
    gap = std::max(gap, (a[i].state.p_W - b[i].state.p_W).norm());
  }
  return gap;
}

class Export : public ::testing::TestWithParam<const char*> {};

TEST_P(Export, ReplayedInputsReproduceTheClosedLoopFlight) {
  const std::string backend = GetParam();
  const fs::path dir = test::scratch_dir(std::string("export_") + backend);
  const Scenario s2 = load_scenario(asset_path("scenarios/paper/s2_x_pd.yaml"), {{{"backend", backend, "test"}}});

  InputExporter csv(s2, dir / "s2.csv");
  const std::vector<LogRow> closed_loop = flown(s2, &csv);
  const RotorSpeedTable table = load_rotor_speed_table(dir / "s2.csv");
  EXPECT_EQ(table.rows().size(), closed_loop.size()) << "a row per physics tick (every tick is logged)";
  const std::string replay_yaml = "duration_s: 15\nbackend: " + backend +
                                  "\ninitial: {p_W_m: [0, 0, 5]}\nairframe: {motor: {time_constant_s: 0, "
                                  "idle_throttle: 0}}\ncontroller: {type: open_loop, rotor_speeds_rad_s: {file: " +
                                  (dir / "s2.csv").string() + "}}\n";
  const double csv_gap_m = max_position_gap_m(closed_loop, flown(parse_scenario(replay_yaml, dir / "replay.yaml")));
  EXPECT_LT(csv_gap_m, 1e-9) << "m, the CSV table";

  InputExporter yaml(s2, dir / "s2.yaml");
  flown(s2, &yaml);
  EXPECT_TRUE(fs::exists(dir / "s2_inputs.csv"));
  const double yaml_gap_m = max_position_gap_m(closed_loop, flown(load_scenario(dir / "s2.yaml")));
  EXPECT_LT(yaml_gap_m, 1e-9) << "m, the scenario file";
  std::printf("%s: replayed within %.3g m (CSV) and %.3g m (scenario file)\n", backend.c_str(), csv_gap_m, yaml_gap_m);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Backends, Export, ::testing::Values("bullet", "analytical"));

// The exported scenario is the one flown: its overrides applied, even of one element of
// a list the file leaves out, and its files found from anywhere.
TEST(Export, TheScenarioFileIsTheScenarioAsFlown) {
  const fs::path dir = test::scratch_dir("export_resolved");
  const Scenario s = load_scenario(asset_path("scenarios/collision/arch.yaml"),
                                   {{{"initial.v_W_m_s[1]", "0.25", "test"}, {"duration_s", "1", "test"}}});
  InputExporter yaml(s, dir / "arch.yaml");
  const std::vector<LogRow> flight = flown(s, &yaml);
  const Scenario replay = load_scenario(dir / "arch.yaml");
  EXPECT_EQ(replay.model->config.vehicles[0].initial.state.v_W, Eigen::Vector3d(0.0, 0.25, 0.0));
  EXPECT_LT(max_position_gap_m(flight, flown(replay)), 1e-9) << "m, with the arch's mesh found by its absolute path";
  fs::remove_all(dir);
}

TEST(Export, RefusesAnUnknownFormat) {
  const Scenario s = load_scenario(asset_path("scenarios/hover.yaml"));
  try {
    InputExporter bad(s, "inputs.txt");
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_STREQ(e.what(), "--export-inputs inputs.txt: the file must end in .csv, .yaml or .yml");
  }
}

}  // namespace
}  // namespace quadsim
