#include "quadsim/scenario/run/fit.hpp"

#include <algorithm>
#include <limits>
#include <system_error>

#include "quadsim/scenario/config/scenario.hpp"
#include "quadsim/scenario/run/detail/log_columns.hpp"
#include "quadsim/scenario/run/json_output.hpp"
#include "quadsim/scenario/run/telemetry.hpp"
#include "quadsim/world/output_file.hpp"

namespace quadsim {

namespace fs = std::filesystem;
using identification::LogSample;

namespace {

void require_readable_size(const fs::path& file) {
  std::error_code ec;
  const std::uintmax_t bytes = fs::file_size(file, ec);
  if (!ec && bytes > kMaxFlightLogBytes) {
    throw ScenarioError({file.string(), 0, 0, "",
                         "a flight log of " + std::to_string(bytes >> 20) + " MiB; quadsim fit reads at most " +
                             std::to_string(kMaxFlightLogBytes >> 20) + " MiB (cut the log to the flight)"});
  }
}

// Four columns NAME1 .. NAME4 (w1 .. w4, w1_cmd .. w4_cmd, u1 .. u4).
std::array<std::size_t, 4> four_columns(const detail::Columns& columns, const char* prefix, const char* suffix,
                                        const std::string& alternative = "") {
  std::array<std::size_t, 4> out{};
  for (std::size_t i = 0; i < 4; ++i) {
    out[i] = columns.require(std::string(prefix).append(std::to_string(i + 1)).append(suffix), alternative);
  }
  return out;
}

bool has_four(const detail::Columns& columns, const char* prefix, const char* suffix) {
  for (int i = 1; i <= 4; ++i) {
    if (!columns.find(std::string(prefix).append(std::to_string(i)).append(suffix))) return false;
  }
  return true;
}

// A field's number, which must be in [low, high].
double bounded(const csv::Table& table, const csv::Line& line, std::size_t column, double low, double high,
               const char* what) {
  const csv::Field& field = line.fields[column];
  const double v = table.number(line, field);
  if (v < low || v > high) table.fail(line.number, field.column, what);
  return v;
}

}  // namespace

std::vector<LogSample> read_flight_log(const fs::path& file, const std::map<std::string, std::string>& rename) {
  require_readable_size(file);
  const csv::Table table(file, "flight log");
  const detail::Columns columns(table, rename);
  for (const char* name : {"vx", "vy", "vz", "p", "q", "r"}) columns.require(name);
  // Rotor speeds, or the ESCs' throttles and the battery's voltage (identification.hpp).
  const bool throttles = !has_four(columns, "w", "") && has_four(columns, "u", "") && columns.find("battery_V");
  const std::array<std::size_t, 4> w = throttles ? four_columns(columns, "u", "")
                                                 : four_columns(columns, "w", "", "or u1 .. u4 and battery_V");
  const std::optional<std::size_t> supply = columns.find("battery_V");
  const bool commanded = has_four(columns, "w", "_cmd");
  const std::array<std::size_t, 4> w_cmd = commanded ? four_columns(columns, "w", "_cmd") : std::array<std::size_t, 4>{};
  const std::optional<std::size_t> contact = columns.find("contact");
  const detail::StateRows rows = detail::read_state_rows(table, columns);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<LogSample> out;
  out.reserve(rows.points.size());
  for (std::size_t r = 0; r < rows.points.size(); ++r) {
    const csv::Line& line = table.lines()[r + 1];
    LogSample s;
    s.t_s = rows.points[r].t_s;
    s.state = rows.points[r].state;
    for (std::size_t i = 0; i < 4; ++i) {
      if (throttles) {
        s.throttle[static_cast<Eigen::Index>(i)] = bounded(table, line, w[i], 0.0, 1.0, "a throttle must be in [0, 1]");
        s.w_rad_s[static_cast<Eigen::Index>(i)] = std::numeric_limits<double>::quiet_NaN();
      } else {
        s.w_rad_s[static_cast<Eigen::Index>(i)] = bounded(table, line, w[i], 0.0, kInf, "a rotor speed must be >= 0 [rad/s]");
      }
      if (commanded) s.w_cmd_rad_s[static_cast<Eigen::Index>(i)] = table.number(line, line.fields[w_cmd[i]]);
    }
    if (throttles) s.supply_V = bounded(table, line, *supply, 1e-9, kInf, "a battery voltage must be > 0 [V]");
    s.in_contact = contact && table.number(line, line.fields[*contact]) != 0.0;
    out.push_back(s);
  }
  return out;
}

AirframeSpec base_airframe(const std::string& base) {
  const fs::path file(base);
  const bool scenario = fs::exists(file) || file.extension() == ".yaml" || file.extension() == ".yml";
  if (!scenario) return {base, airframe_preset(base)};
  const Scenario s = load_scenario(file);
  if (s.spec->vehicles.size() != 1) {
    throw ScenarioError({file.string(), 0, 0, "",
                         "has " + std::to_string(s.spec->vehicles.size()) +
                             " vehicles; --airframe takes a scenario of one, or a preset"});
  }
  return s.spec->vehicles.front().airframe;
}

FitReport fit_flight_log(const FitRequest& request) {
  const std::vector<LogSample> samples = read_flight_log(request.log, request.columns);
  const double t0 = samples.front().t_s, t1 = samples.back().t_s;
  const double split_s = t0 + (1.0 - request.held_out_fraction) * (t1 - t0);
  const auto split = static_cast<std::size_t>(
      std::lower_bound(samples.begin(), samples.end(), split_s, [](const LogSample& s, double t) { return s.t_s < t; }) -
      samples.begin());
  const std::span<const LogSample> all(samples);
  const std::span<const LogSample> training = all.first(split), held_out = all.subspan(split);
  const double longest_s = kPredictionWindows_s.back();
  if (held_out.size() < 2 || held_out.back().t_s - held_out.front().t_s < longest_s) {
    const double from_s = held_out.empty() ? t1 : held_out.front().t_s;
    throw identification::FitError("the held-out part (the log's last " + number_text(100.0 * request.held_out_fraction) +
                                   " %, t = " + number_text(from_s) + " .. " + number_text(t1) +
                                   " s) is shorter than the " + number_text(longest_s) +
                                   " s prediction window; log a longer flight");
  }
  FitReport report;
  report.result = identification::fit(request.base.params, training, request.settings);
  report.fitted = request.base;
  report.fitted.params = report.result.fitted;
  report.training_rows = training.size();
  report.held_out_rows = held_out.size();
  report.held_out_from_s = held_out.front().t_s;
  const double g = request.settings.gravity_m_s2;
  for (double window_s : kPredictionWindows_s) {
    const double from_s = report.held_out_from_s;
    report.predictions.push_back({identification::prediction_error(request.base.params, all, from_s, window_s, g),
                                  identification::prediction_error(report.fitted.params, all, from_s, window_s, g)});
  }
  return report;
}

namespace {

Json error_json(const identification::PredictionError& e) {
  return {{"position_rms_m", e.position_rms_m},
          {"position_max_m", e.position_max_m},
          {"attitude_rms_deg", e.attitude_rms_deg},
          {"attitude_max_deg", e.attitude_max_deg}};
}

// A stage's residual RMS as two triples, named for their rows.
Json stage_json(const identification::FitStage& stage, const char* first3, const char* last3) {
  const std::array<double, 6>& rms = stage.residual_rms;
  return {{"windows", stage.windows},
          {"iterations", stage.iterations},
          {"residual_rms", {{first3, {rms[0], rms[1], rms[2]}}, {last3, {rms[3], rms[4], rms[5]}}}}};
}

Json fit_json(const FitRequest& request, const FitReport& report) {
  const identification::FitResult& r = report.result;
  Json fitted = Json::array();
  for (identification::FitParameter p : request.settings.fit) fitted.push_back(std::string(name_of(p)));
  Json parameters = Json::array();
  for (const identification::FittedValue& v : r.values) {
    parameters.push_back({{"key", v.key},
                          {"base", v.base},
                          {"equation_error", v.equation_error},
                          {"fitted", v.fitted},
                          {"std_error", v.std_error}});
  }
  Json predictions = Json::array();
  for (const PredictionComparison& p : report.predictions) {
    predictions.push_back({{"window_s", p.base.window_s},
                           {"windows", p.base.windows.size()},
                           {"base", error_json(p.base)},
                           {"fitted", error_json(p.fitted)}});
  }
  return {{"log", request.log.string()},
          {"base", request.base_name},
          {"fit", fitted},
          {"gravity_m_s2", request.settings.gravity_m_s2},
          {"window_s", request.settings.window_s},
          {"refine_window_s", request.settings.refine_window_s},
          {"training", {{"rows", report.training_rows},
                        {"equation_error", stage_json(r.equation_error, "a_W_m_s2", "wdot_B_rad_s2")},
                        {"refinement", stage_json(r.refinement, "p_W_m", "attitude_rad")},
                        {"motor_rows", r.motor_rows}}},
          {"held_out", {{"rows", report.held_out_rows}, {"from_s", report.held_out_from_s}}},
          {"parameters", parameters},
          {"prediction", predictions}};
}

void write_prediction_csv(const FitReport& report, const fs::path& file) {
  CsvFile csv(file, "window_s,t0_s,base_position_m,base_attitude_deg,fitted_position_m,fitted_attitude_deg");
  for (const PredictionComparison& p : report.predictions) {
    for (std::size_t i = 0; i < p.base.windows.size(); ++i) {
      const identification::WindowError &b = p.base.windows[i], &f = p.fitted.windows[i];
      csv.append_row({p.base.window_s, b.t0_s, b.position_m, b.attitude_deg, f.position_m, f.attitude_deg});
    }
  }
  csv.finish();
}

}  // namespace

void write_fit_outputs(const FitRequest& request, const FitReport& report, const fs::path& out_dir) {
  create_output_directory(out_dir);
  write_text_file(out_dir / "airframe.yaml", "# quadsim fit " + request.log.string() + " --airframe " + request.base_name +
                                                 " (docs/fit.md): paste into a scenario\n" + airframe_yaml(report.fitted));
  write_prediction_csv(report, out_dir / "prediction.csv");
  write_json_file(fit_json(request, report), out_dir / "fit.json");
}

}  // namespace quadsim
