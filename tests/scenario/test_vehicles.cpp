// Scenarios with a `vehicles:` list: a one-vehicle file written either way gives the
// same bytes, every key of every vehicle is validated with its file:line:column, the
// expectations name their vehicles, and the outputs are one telemetry file per vehicle
// and a summary with each vehicle and every contact between them.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "quadsim/scenario/run/run.hpp"
#include "scratch.hpp"

namespace quadsim {
namespace {

namespace fs = std::filesystem;

// summary.json without its wall-clock fields, which no two runs share.
std::string summary_without_timing(const fs::path& file) {
  nlohmann::json j = nlohmann::json::parse(test::read_file(file));
  j.erase("wall_time_s");
  j.erase("real_time_factor");
  return j.dump(1);
}

RunReport run_into(const std::string& yaml, const fs::path& out) {
  RunRequest request;
  request.out_dir = out;
  return run_scenario(parse_scenario(yaml, "same.yaml"), request);
}

TEST(Vehicles, AOneVehicleFileWrittenEitherWayGivesTheSameBytes) {
  const std::string world =
      "duration_s: 3\nseed: 7\nworld: {obstacles: [{name: post, shape: cylinder, radius_m: 0.05, half_height_m: 1, "
      "p_W_m: [1.0, 0.4, 1]}]}\nexpectations:\n  - no_collision: true\n  - max_tilt: 30\n"
      "  - metric: {signal: x, name: rms_error, max: 1}\n";
  const std::string vehicle =
      "airframe: {mass_kg: 0.5}\ninitial: {p_W_m: [0, 0, 1]}\nsensors: {noise: true}\n"
      "reference: {type: axes, x: {type: step, t_s: 0.5, initial: 0, final: 1}, z: 1}\n";
  std::string listed = "vehicles:\n  - name: solo\n";
  for (std::size_t start = 0, end; start < vehicle.size(); start = end + 1) {
    end = vehicle.find('\n', start);
    listed += "    " + vehicle.substr(start, end - start) + "\n";
  }
  const fs::path out = test::scratch_dir("either_way");
  const RunReport root = run_into(world + vehicle, out / "root");
  const RunReport list = run_into(world + listed, out / "list");
  EXPECT_EQ(root.outcome, Outcome::ok);
  EXPECT_EQ(test::read_file(out / "root/telemetry.csv"), test::read_file(out / "list/telemetry.csv"));
  EXPECT_EQ(summary_without_timing(out / "root/summary.json"), summary_without_timing(out / "list/summary.json"));
  EXPECT_GT(test::read_file(out / "list/telemetry.csv").size(), 100000u);
  fs::remove_all(out);
}

TEST(Vehicles, EachVehicleHasItsTelemetryAndTheSummaryEveryContactBetweenThem) {
  const fs::path out = test::scratch_dir("head_on");
  RunRequest request;
  request.out_dir = out;
  const RunReport r = run_scenario(load_scenario(asset_path("scenarios/swarm/head_on.yaml")), request);
  EXPECT_EQ(r.outcome, Outcome::ok);
  EXPECT_TRUE(fs::exists(out / "telemetry_red.csv"));
  EXPECT_TRUE(fs::exists(out / "telemetry_blue.csv"));
  EXPECT_FALSE(fs::exists(out / "telemetry.csv"));
  const std::string summary = test::read_file(out / "summary.json");
  EXPECT_NE(summary.find(R"("telemetry": "telemetry_blue.csv")"), std::string::npos);
  const nlohmann::json strike = nlohmann::json::parse(summary).at("inter_vehicle_contacts").at(0);
  EXPECT_GT(strike.at("t_s").get<double>(), 0.0);
  EXPECT_EQ(strike.at("phase"), "begin");
  EXPECT_EQ(strike.at("other"), "blue");
  EXPECT_EQ(strike.at("part"), "rotor_1");
  EXPECT_NE(summary.find(R"("vehicle": "red")"), std::string::npos);
  EXPECT_NE(summary.find(R"("other_part": "rotor_1")"), std::string::npos);
  fs::remove_all(out);
}

std::string error_of(const std::string& yaml) { return test::scenario_error(yaml, "v.yaml"); }

const std::string kTwo =
    "vehicles:\n  - {name: a, initial: {p_W_m: [0, 0, 1]}}\n  - {name: b, initial: {p_W_m: [2, 0, 1]}}\n";

TEST(Vehicles, EveryVehicleKeyIsCheckedWhereItIsWritten) {
  EXPECT_EQ(error_of("vehicles:\n  - {name: a}\n  - {name: a, initial: {p_W_m: [3, 0, 1]}}\n"),
            "v.yaml:3:12: 'vehicles[1].name' \"a\" is not unique");
  EXPECT_EQ(error_of("vehicles:\n  - {name: a, initial: {p_W_m: [0, 0, 1]}}\n"
                     "  - {name: b, initial: {p_W_m: [0.3, 0.2, 1]}}\n"),
            "v.yaml:3:32: 'vehicles[1].initial.p_W_m' starts inside vehicle \"a\" (their collision shapes overlap)");
  EXPECT_EQ(error_of("vehicles:\n  - {name: a, airframe: {mass_kg: -1}}\n"),
            "v.yaml:2:35: 'vehicles[0].airframe.mass_kg' must be > 0 (got -1)");
  EXPECT_EQ(error_of("vehicles:\n  - {name: a, sensors: {imu: {rate_hz: 300}}}\n"),
            "v.yaml:2:40: 'vehicles[0].sensors.imu.rate_hz' must divide the physics rate 1000 Hz (got 300 Hz)");
  EXPECT_EQ(error_of("vehicles:\n  - {name: a, initail: {}}\n"),
            "v.yaml:2:15: unknown key 'initail' in 'vehicles[0]'; did you mean 'initial'?");
  EXPECT_EQ(error_of("vehicles:\n  - {name: a/b}\n"),
            "v.yaml:2:12: 'vehicles[0].name' must be letters, digits, '_', '-' or '.' (got 'a/b')");
  EXPECT_EQ(error_of("airframe: {mass_kg: 1}\n" + kTwo),
            "v.yaml:1:11: 'airframe' belongs in each entry of 'vehicles' (this scenario lists its vehicles)");
  EXPECT_EQ(error_of("vehicles: []\n"), "v.yaml:1:11: 'vehicles' must be a list of vehicles");
  EXPECT_EQ(error_of("world: {obstacles: [{name: b, shape: sphere, p_W_m: [9, 9, 9]}]}\n" + kTwo),
            "v.yaml:4:12: 'vehicles[1].name' \"b\" already names an obstacle");
  EXPECT_EQ(error_of("world: {downwash: {range_m: -2}}\n"),
            "v.yaml:1:29: 'world.downwash.range_m' must be > 0 (got -2)");
}

TEST(Vehicles, ExpectationsNameTheirVehicles) {
  EXPECT_EQ(error_of(kTwo + "expectations:\n  - final_position: {p_W_m: [0, 0, 1]}\n"),
            "v.yaml:5:21: 'expectations[0].final_position' needs a 'vehicle' with several vehicles");
  EXPECT_EQ(error_of(kTwo + "expectations:\n  - max_tilt: {vehicle: c, max_deg: 5}\n"),
            "v.yaml:5:25: no vehicle named 'c'; did you mean 'a'?");
  EXPECT_EQ(error_of(kTwo + "expectations:\n  - collides_with: {vehicle: a, name: a}\n"),
            "v.yaml:5:39: a vehicle cannot collide with itself");
  EXPECT_EQ(error_of(kTwo + "expectations:\n  - collides_with: {vehicle: a, name: c}\n"),
            "v.yaml:5:39: no obstacle or vehicle named 'c'; did you mean 'a'?");
  EXPECT_EQ(error_of(kTwo + "expectations:\n  - min_separation: {min_m: 1, vehicles: [a]}\n"),
            "v.yaml:5:42: 'expectations[0].min_separation.vehicles' must name at least two vehicles");
  EXPECT_EQ(error_of("expectations:\n  - min_separation: {min_m: 1}\n"),
            "v.yaml:2:21: min_separation needs at least two vehicles");
  EXPECT_EQ(error_of("expectations:\n  - final_position: {vehicle: a, p_W_m: [0, 0, 1]}\n"),
            "v.yaml:2:31: 'expectations[0].final_position.vehicle' names a vehicle, but the scenario has only one")
      << "one vehicle: nothing to name";
  const Scenario s = parse_scenario(kTwo + "expectations:\n  - final_position: {vehicle: b, p_W_m: [2, 0, 1]}\n"
                                           "  - no_collision: true\n  - min_separation: {min_m: 1.5}\n",
                                    "v.yaml");
  EXPECT_EQ(s.expectations[0].vehicle, 1);
  EXPECT_EQ(s.expectations[0].label, "b: final_position (2, 0, 1) +- 0.1 m");
  EXPECT_EQ(s.expectations[1].vehicle, kAllVehicles);
  EXPECT_EQ(s.expectations[2].label, "min_separation 1.5 m (all pairs)");
}

}  // namespace
}  // namespace quadsim
