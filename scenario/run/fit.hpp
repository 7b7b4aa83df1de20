#pragma once
// `quadsim fit` (docs/fit.md): a flight log read by telemetry.csv's column names, an
// airframe's parameters fitted on its first part (estimation/identification.hpp), and the
// base's and the fit's prediction errors on the rest, over windows of 0.5, 1 and 2 s.
// Writes fit.json, airframe.yaml (the fitted airframe as a scenario's `airframe:` block)
// and prediction.csv (every held-out window's errors).

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "quadsim/estimation/identification.hpp"
#include "quadsim/scenario/config/spec.hpp"

namespace quadsim {

// A flight log's rows, by telemetry.csv's names (docs/fit.md): t [s]; x, y, z [m]; vx, vy,
// vz [m/s], all in W; the attitude as phi, theta, psi (ZYX) [rad] or qw, qx, qy, qz
// (q_WB); p, q, r [rad/s] in B; w1..w4 [rad/s], or the ESCs' throttles u1..u4 [0, 1] and
// the battery's loaded voltage battery_V [V] (power.csv's names); optionally
// w1_cmd..w4_cmd [rad/s] and contact (0 or 1). `columns` maps a telemetry name to the
// log's. Throws ScenarioError at
// the file's line and column: a missing column, a field that is not a finite number,
// times that do not increase, fewer than two rows; and for a file over kMaxFlightLogBytes.
std::vector<identification::LogSample> read_flight_log(const std::filesystem::path& file,
                                                       const std::map<std::string, std::string>& columns = {});

// The largest log read (its whole text is held while it is parsed) [B]: 256 MiB, about
// 450,000 rows of telemetry.csv.
inline constexpr std::uintmax_t kMaxFlightLogBytes = 256u << 20;

// The base airframe BASE names: a preset (models/airframe.hpp), or a scenario file's
// vehicle. Throws ScenarioError for a scenario of several vehicles or a bad file, and
// std::invalid_argument naming the presets for a name that is neither.
AirframeSpec base_airframe(const std::string& base);

struct FitRequest {
  std::filesystem::path log;
  std::map<std::string, std::string> columns;
  std::string base_name;  // what --airframe named
  AirframeSpec base;
  identification::FitSettings settings;
  double held_out_fraction = 0.3;  // the log's last part, never fitted on [-]
};

// The base's and the fit's prediction error over one window length.
struct PredictionComparison {
  identification::PredictionError base, fitted;
};

struct FitReport {
  identification::FitResult result;
  AirframeSpec fitted;  // the base's spec with the estimates
  std::size_t training_rows = 0, held_out_rows = 0;
  double held_out_from_s = 0.0;  // the first held-out row's time [s]
  std::vector<PredictionComparison> predictions;  // 0.5, 1, 2 s
};

// The window lengths of the prediction error [s].
inline constexpr std::array<double, 3> kPredictionWindows_s{0.5, 1.0, 2.0};

// Reads the log, fits, predicts. Throws ScenarioError for a bad log and
// identification::FitError for a fit that cannot be made.
FitReport fit_flight_log(const FitRequest& request);

// out_dir/fit.json, out_dir/airframe.yaml, out_dir/prediction.csv. Throws OutputError.
void write_fit_outputs(const FitRequest& request, const FitReport& report, const std::filesystem::path& out_dir);

}  // namespace quadsim
