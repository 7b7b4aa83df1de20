#include "apps/paper.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "apps/flight_plots.hpp"
#include "quadsim/controllers/fuzzy_controller.hpp"
#include "quadsim/scenario/config/config_files.hpp"
#include "quadsim/scenario/config/controller_registry.hpp"
#include "quadsim/scenario/video/camera_preset.hpp"
#include "quadsim/scenario/run/json_output.hpp"
#include "quadsim/scenario/config/kinds.hpp"
#include "quadsim/scenario/batch/suite.hpp"
#include "quadsim/scenario/video/video_recorder.hpp"

namespace quadsim {

namespace {

namespace fs = std::filesystem;

// The six experiments of Section 3 and the signal each one is judged on.
struct StudyCase {
  const char* id;
  const char* stem;  // file stem without the controller, e.g. s1_altitude
  TrackedSignal signal;
  bool step;   // a step response (S1-S3), else sine tracking (S4-S6)
  int figure;  // the paper's figure
};

constexpr StudyCase kCases[] = {
    {"S1", "s1_altitude", TrackedSignal::z, true, 7},
    {"S2", "s2_x", TrackedSignal::x, true, 8},
    {"S3", "s3_y", TrackedSignal::y, true, 9},
    {"S4", "s4_pitch", TrackedSignal::theta, false, 10},
    {"S5", "s5_roll", TrackedSignal::phi, false, 11},
    {"S6", "s6_yaw", TrackedSignal::psi, false, 12},
};
// The paper's two controllers, by their types' names (scenario/config/controller_registry.hpp).
constexpr std::string_view kControllers[] = {"pd", "fuzzy"};

// S4-S6 are judged over [2 s, 10 s] (docs/controllers.md).
constexpr double kSineWindowBegin_s = 2.0;
constexpr double kSineWindowEnd_s = 10.0;
// Robustness: the steady-state error of S1-S3 stays within this [m].
constexpr double kRobustSteadyStateError_m = 0.05;
// Bullet against analytical: metrics agree within 5 %, or within the resolution below
// when both are near zero (a relative difference of two tiny numbers means nothing).
constexpr double kAgreementFraction = 0.05;
constexpr double kTimeResolution_s = 0.01;
constexpr double kOvershootResolution_percent = 0.1;
constexpr double kErrorResolution_m = 1e-3;

// Wind: judged from this time on, when every S1-S3 step has settled (within 6 s of steps
// at 1 s and 3 s); the gust starts then.
constexpr double kDisturbedFrom_s = 9.0;
// The wind rows' specifications: what a user flying outdoors needs of a position hold.
constexpr double kWindSteadyStateError_m = 0.25;  // in 5 m/s constant wind, and 3 m/s after the gust
constexpr double kGustPeak_m = 0.5;               // the 3 m/s gust's peak deviation
constexpr double kTurbulenceRms_m = 0.5;          // in moderate turbulence
constexpr double kTurbulencePeak_m = 1.5;
// The constant wind and the gust's amplitude [m/s].
constexpr double kWindSpeed_m_s = 5.0;
constexpr double kGustSpeed_m_s = 3.0;

enum class Variant { nominal, noise, mass_low, mass_high, analytical, wind, turbulence, gust };
constexpr Variant kVariants[] = {Variant::noise, Variant::mass_low,   Variant::mass_high, Variant::analytical,
                                 Variant::wind,  Variant::turbulence, Variant::gust};
bool is_wind(Variant v) { return v == Variant::wind || v == Variant::turbulence || v == Variant::gust; }

struct VariantName {
  const char* label;   // for the report
  const char* suffix;  // appended to the scenario name, for runs/NAME
};

VariantName variant_name(Variant v) {
  switch (v) {
    case Variant::nominal:
      return {"nominal", ""};
    case Variant::noise:
      return {"sensor noise", "+noise"};
    case Variant::mass_low:
      return {"mass -20 %", "+mass-20"};
    case Variant::mass_high:
      return {"mass +20 %", "+mass+20"};
    case Variant::analytical:
      return {"analytical backend", "+analytical"};
    case Variant::wind:
      return {"wind 5 m/s", "+wind"};
    case Variant::turbulence:
      return {"moderate turbulence", "+turbulence"};
    case Variant::gust:
      return {"gust 3 m/s", "+gust"};
  }
  return {"?", ""};
}

const char* label(Variant v) { return variant_name(v).label; }

struct RunKey {
  const StudyCase* study;
  std::string_view controller;
  Variant variant;
};

// One run's numbers on its case's signal.
struct CaseMetrics {
  std::optional<StepMetrics> step;  // S1-S3
  TrackingMetrics tracking{};       // after the step (S1-S3), or over [2, 10] s (S4-S6)
  ControlEffort effort{};           // over the same window
  TrackingMetrics disturbed{};      // S1-S3: from kDisturbedFrom_s on (the wind rows' RMS and peak)
};

struct StudyRun {
  RunKey key;
  RunReport report;
  CaseMetrics metrics;
};

// --- Building the runs ----------------------------------------------------------------

Expectation bound_on(TrackedSignal signal, MetricKind metric, double max, double after_s = 0.0) {
  MetricBound bound;
  bound.signal = signal;
  bound.metric = metric;
  bound.max = max;
  bound.window.after_s = after_s;
  std::ostringstream label;
  label << name_of(metric) << " of " << name_of(signal) << " <= " << max;
  if (after_s > 0.0) label << " after " << after_s << " s";
  return {bound, label.str()};
}

// The specification of a variant's row.
std::vector<Expectation> specification(const StudyCase& study, Variant v) {
  const TrackedSignal x = study.signal;
  switch (v) {
    case Variant::analytical:  // judged by agreement with Bullet instead
    case Variant::nominal:
      return {};
    case Variant::wind:
      return {bound_on(x, MetricKind::steady_state_error, kWindSteadyStateError_m)};
    case Variant::gust:
      return {bound_on(x, MetricKind::steady_state_error, kWindSteadyStateError_m),
              bound_on(x, MetricKind::max_error, kGustPeak_m, kDisturbedFrom_s)};
    case Variant::turbulence:
      return {bound_on(x, MetricKind::rms_error, kTurbulenceRms_m, kDisturbedFrom_s),
              bound_on(x, MetricKind::max_error, kTurbulencePeak_m, kDisturbedFrom_s)};
    case Variant::noise:
    case Variant::mass_low:
    case Variant::mass_high:
      return {bound_on(x, MetricKind::steady_state_error, kRobustSteadyStateError_m)};
  }
  return {};
}

// The wind's direction: along the case's horizontal axis (y for S3, else x; a horizontal
// wind for the altitude step too) [m/s].
Eigen::Vector3d along_axis(const StudyCase& study, double value) {
  const bool y = study.signal == TrackedSignal::y;
  return {y ? 0.0 : value, y ? value : 0.0, 0.0};
}

std::vector<double> as_list(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// A variant is the nominal spec with a few values set, validated as the file is.
Scenario variant_of(const Scenario& nominal, const StudyCase& study, Variant v) {
  const std::string origin = std::string("quadsim paper (") + label(v) + ")";
  ScenarioSpec s = *nominal.spec;
  s.name = nominal.name + variant_name(v).suffix;
  switch (v) {
    case Variant::noise:
      set_value(s, "sensors.noise", true, origin);
      set_value(s, "sensors.measurement", std::string("sensors"), origin);
      break;
    case Variant::mass_low:
      set_value(s, "controller.mass_error", -0.2, origin);
      break;
    case Variant::mass_high:
      set_value(s, "controller.mass_error", 0.2, origin);
      break;
    case Variant::analytical:
      set_value(s, "backend", std::string("analytical"), origin);
      break;
    case Variant::wind:
      set_value(s, "world.wind.mean_W_m_s", as_list(along_axis(study, kWindSpeed_m_s)), origin);
      break;
    case Variant::turbulence:
      set_value(s, "world.wind.turbulence.intensity", std::string("moderate"), origin);
      break;
    case Variant::gust: {
      DiscreteGust g;
      g.amplitude_W_m_s = along_axis(study, kGustSpeed_m_s);
      g.length_m = {5.0, 5.0, 5.0};
      g.start_s = Eigen::Vector3d::Constant(kDisturbedFrom_s);
      g.speed_m_s = 5.0;
      s.world.wind.gusts = {g};
      s.sources.set_by(FieldPath::parse("world.wind.gusts"), origin);
      break;
    }
    case Variant::nominal:
      break;
  }
  Scenario out = compile(s);
  out.expectations = specification(study, v);
  return out;
}

void add_runs(const PaperOptions& options, std::vector<Scenario>& scenarios, std::vector<RunKey>& keys) {
  for (const StudyCase& study : kCases) {
    for (std::string_view c : kControllers) {
      const fs::path file = options.scenario_dir / (std::string(study.stem) + "_" + std::string(c) + ".yaml");
      const Scenario nominal = load_scenario(file);
      scenarios.push_back(nominal);
      keys.push_back({&study, c, Variant::nominal});
      if (!study.step) continue;
      for (Variant v : kVariants) {
        scenarios.push_back(variant_of(nominal, study, v));
        keys.push_back({&study, c, v});
      }
    }
  }
}

// --- Metrics --------------------------------------------------------------------------

// One run's numbers on its case's signal, as the run goes. Control effort is what the
// rotors actually produced, U = M w^2 (models/mixer.hpp), not the command: a saturated
// command would otherwise count effort that was never spent.
class CaseMonitor final : public RowSink {
 public:
  CaseMonitor(const StudyCase& study, const Scenario& s)
      : study_(study),
        M_(allocation_matrix(s.model->config.vehicles.front().airframe)),
        hover_thrust_N_(s.model->config.vehicles.front().airframe.mass_kg * -s.model->config.world.g_W_m_s2.z()),
        step_(set_point(final_reference(s, 0), study.signal)) {
    if (!study.step) start(kSineWindowBegin_s, kSineWindowEnd_s);
  }

  void on_row(int, const LogRow& row) override {
    const SignalSample x = signal_sample(row, study_.signal);
    if (study_.step) {
      step_.add(x.t_s, x.reference, x.actual);
      // S1-S3: tracking and effort from the step to the end.
      if (!tracking_ && step_.step_time_s()) start(*step_.step_time_s(), kInfinity);
    }
    if (study_.step) disturbed_.add(x.t_s, x.reference, x.actual);
    if (!tracking_) return;
    tracking_->add(x.t_s, x.reference, x.actual);
    effort_->add(x.t_s, M_ * row.w_rad_s.cwiseAbs2());
  }

  CaseMetrics result() const {
    CaseMetrics m;
    if (study_.step) {
      m.step = step_.result();
      m.disturbed = disturbed_.result();
    }
    m.tracking = tracking_->result();
    m.effort = effort_->result();
    return m;
  }

 private:
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();
  void start(double begin_s, double end_s) {
    tracking_.emplace(begin_s, end_s);
    effort_.emplace(hover_thrust_N_, begin_s, end_s);
  }

  const StudyCase& study_;
  Eigen::Matrix4d M_;
  double hover_thrust_N_;
  StepAccumulator step_;
  std::optional<TrackingAccumulator> tracking_;
  std::optional<EffortAccumulator> effort_;
  TrackingAccumulator disturbed_{kDisturbedFrom_s, kInfinity};
};

const StudyRun* find_run(const std::vector<StudyRun>& runs, const StudyCase& study, std::string_view c, Variant v) {
  for (const StudyRun& r : runs) {
    if (r.key.study == &study && r.key.controller == c && r.key.variant == v) return &r;
  }
  return nullptr;
}

// --- Agreement and claims -------------------------------------------------------------

struct Agreement {
  const StudyCase* study;
  std::string_view controller;
  std::string metric;
  double bullet, analytical;
  bool agrees;
};

bool agree(double a, double b, double resolution) {
  if (!std::isfinite(a) || !std::isfinite(b)) return a == b;
  return std::abs(a - b) <= std::max(kAgreementFraction * std::abs(a), resolution);
}

std::vector<Agreement> agreements(const std::vector<StudyRun>& runs) {
  std::vector<Agreement> out;
  for (const StudyCase& study : kCases) {
    if (!study.step) continue;
    for (std::string_view c : kControllers) {
      const StudyRun* b = find_run(runs, study, c, Variant::nominal);
      const StudyRun* a = find_run(runs, study, c, Variant::analytical);
      const StepMetrics& sb = *b->metrics.step;
      const StepMetrics& sa = *a->metrics.step;
      const auto add = [&](const char* name, double vb, double va, double resolution) {
        out.push_back({&study, c, name, vb, va, agree(vb, va, resolution)});
      };
      add("rise_time_s", sb.rise_time_s, sa.rise_time_s, kTimeResolution_s);
      add("settling_time_s", sb.settling_time_s, sa.settling_time_s, kTimeResolution_s);
      add("overshoot_percent", sb.overshoot_percent, sa.overshoot_percent, kOvershootResolution_percent);
      add("steady_state_error", sb.steady_state_error, sa.steady_state_error, kErrorResolution_m);
      add("rms_error", b->metrics.tracking.rms_error, a->metrics.tracking.rms_error, kErrorResolution_m);
    }
  }
  return out;
}

struct Claim {
  std::string text;
  bool holds;
  std::string evidence;
  std::string why = {};  // for a claim that does not hold: the reason, with its numbers
};

// What the paper's scenarios fly (their controllers' default designs, assets/rules/): the
// gains the report's explanations are computed from.
struct Designs {
  AirframeParams airframe = luukkonen2011();
  double g_m_s2 = 9.81;
  PdConfig pd = pd_config_from_design(load_pd_design(asset_path("rules/pd.yaml")), airframe, g_m_s2);
  FuzzyConfig fuzzy = load_fuzzy_config(asset_path("rules/fuzzy.yaml"), airframe, g_m_s2);
};

// A fuzzy channel's gain on the error at zero error and rate: the slope of its command,
// kp = 3 gain / s_e inside the band where the diagonal table is linear (docs/controllers.md).
double small_signal_kp(const FuzzyChannel& channel) {
  constexpr double h = 1e-4;
  return (channel_command(channel, h, 0.0) - channel_command(channel, -h, 0.0)) / (2.0 * h);
}

// The horizontal position error at which a proportional position loop of gain kp [rad/m]
// holds the tilt that balances the drag of a steady wind: tan(tilt) = D w / (m g), and
// tilt = kp e, so e = atan(D w / (m g)) / kp [m].
double wind_offset_m(const Designs& d, double kp_rad_m, double wind_m_s) {
  return std::atan(d.airframe.linear_drag_kg_s.x() * wind_m_s / (d.airframe.mass_kg * d.g_m_s2)) / kp_rad_m;
}

std::string fmt(double v, int precision = 3) {
  std::ostringstream out;
  out << std::setprecision(precision) << v;
  return out.str();
}

// Why "fuzzy has less overshoot and steady-state error on altitude" does not hold here.
std::string why_pd_has_no_altitude_error(const Designs& d) {
  const PdGains& z = d.pd.z;
  return "erratum E12 (docs/model.md): Eq. (42) as printed has no m g / (C_phi C_theta) feed-forward in U1, and "
         "without it a pure PD holds m g / kp_z = " +
         fmt(d.airframe.mass_kg * d.g_m_s2 / z.kp) + " m below its set point (kp_z = " + fmt(z.kp, 4) +
         " N/m), which the fuzzy's error would beat; with the feed-forward the PD has none, and its widely separated "
         "poles put the closed-loop zero kp_z / kd_z = " +
         fmt(z.kp / z.kd) + " rad/s next to the slow pole, so it does not overshoot either (docs/controllers.md)";
}

// Why "PD does better on y" does not hold here.
std::string why_y_loops_tie(const Designs& d) {
  return "no erratum: the paper tabulates fuzzy rules for altitude only (Table 1), so here both y loops are placed "
         "by the same method with the same slow pole (docs/controllers.md; kp_y " +
         fmt(d.pd.y.kp, 4) + " rad/m PD, " + fmt(small_signal_kp(d.fuzzy.y), 4) +
         " rad/m fuzzy), and a 5 m step runs both into the same tilt limit (" + fmt(d.pd.limits.tilt_max_rad) +
         " rad): they settle within a few percent of each other, and which is ahead follows the tuning, not the "
         "kind of controller";
}

std::vector<Claim> claims(const std::vector<StudyRun>& runs, const Designs& designs) {
  const StudyCase& s1 = kCases[0];
  const StudyCase& s3 = kCases[2];
  const StepMetrics& pd1 = *find_run(runs, s1, "pd", Variant::nominal)->metrics.step;
  const StepMetrics& fz1 = *find_run(runs, s1, "fuzzy", Variant::nominal)->metrics.step;
  const StudyRun& pd3 = *find_run(runs, s3, "pd", Variant::nominal);
  const StudyRun& fz3 = *find_run(runs, s3, "fuzzy", Variant::nominal);
  std::vector<Claim> out;
  out.push_back({"PD rises and settles faster on altitude (S1)",
                 pd1.rise_time_s < fz1.rise_time_s && pd1.settling_time_s < fz1.settling_time_s,
                 "rise " + fmt(pd1.rise_time_s) + " s PD vs " + fmt(fz1.rise_time_s) + " s fuzzy; settling " +
                     fmt(pd1.settling_time_s) + " s vs " + fmt(fz1.settling_time_s) + " s"});
  out.push_back({"Fuzzy has less overshoot and steady-state error on altitude (S1)",
                 fz1.overshoot_percent < pd1.overshoot_percent && fz1.steady_state_error < pd1.steady_state_error,
                 "overshoot " + fmt(fz1.overshoot_percent) + " % fuzzy vs " + fmt(pd1.overshoot_percent) +
                     " % PD; steady-state error " + fmt(fz1.steady_state_error) + " m vs " +
                     fmt(pd1.steady_state_error) + " m",
                 why_pd_has_no_altitude_error(designs)});
  const double pd_settle = pd3.metrics.step->settling_time_s, fz_settle = fz3.metrics.step->settling_time_s;
  out.push_back({"PD does better on y (S3): it settles sooner with a smaller RMS error",
                 pd_settle < fz_settle && pd3.metrics.tracking.rms_error < fz3.metrics.tracking.rms_error,
                 "settling " + fmt(pd_settle) + " s PD vs " + fmt(fz_settle) + " s fuzzy; RMS error " +
                     fmt(pd3.metrics.tracking.rms_error) + " m vs " + fmt(fz3.metrics.tracking.rms_error) + " m",
                 why_y_loops_tie(designs)});
  for (Claim& c : out) {
    if (c.holds) c.why.clear();
  }
  return out;
}

bool passed(const StudyRun& r) { return r.key.variant == Variant::analytical || r.report.outcome == Outcome::ok; }

// --- Report files ---------------------------------------------------------------------

struct Study {
  Designs designs;
  std::vector<StudyRun> runs;
  std::vector<Agreement> agreement;
  std::vector<Claim> claims;
  bool all_specifications_hold = true;   // the paper's, robustness and agreement
  bool wind_specifications_hold = true;  // the wind rows', reported apart from the paper's
};

Json metrics_json(const CaseMetrics& m) {
  Json j = Json::object();
  if (m.step) {
    j["rise_time_s"] = m.step->rise_time_s;
    j["settling_time_s"] = m.step->settling_time_s;
    j["overshoot_percent"] = m.step->overshoot_percent;
    j["steady_state_error"] = m.step->steady_state_error;
    j["rms_error_after_9_s"] = m.disturbed.rms_error;
    j["max_error_after_9_s"] = m.disturbed.max_error;
  }
  j["rms_error"] = m.tracking.rms_error;
  j["max_error"] = m.tracking.max_error;
  j["thrust_effort_rms_N"] = m.effort.thrust_rms_N;
  j["torque_effort_rms_Nm"] = m.effort.torque_rms_Nm;
  return j;
}

void write_report_json(const Study& study, const fs::path& file) {
  Json runs = Json::array(), agreement = Json::array(), claims = Json::array();
  for (const StudyRun& r : study.runs) {
    runs.push_back({{"scenario", r.key.study->id},
                    {"name", r.report.name},
                    {"controller", r.key.controller},
                    {"variant", label(r.key.variant)},
                    {"backend", name_of(r.report.backend)},
                    {"status", name_of(r.report.outcome)},
                    {is_wind(r.key.variant) ? "wind_specification_holds" : "specification_holds", passed(r)},
                    {"metrics", metrics_json(r.metrics)}});
  }
  for (const Agreement& a : study.agreement) {
    agreement.push_back({{"scenario", a.study->id},
                         {"controller", a.controller},
                         {"metric", a.metric},
                         {"bullet", a.bullet},
                         {"analytical", a.analytical},
                         {"agrees", a.agrees}});
  }
  for (const Claim& c : study.claims)
    claims.push_back({{"claim", c.text}, {"holds", c.holds}, {"evidence", c.evidence}, {"why", c.why}});
  write_json_file({{"all_specifications_hold", study.all_specifications_hold},
                   {"wind_specifications_hold", study.wind_specifications_hold},
                   {"runs", runs},
                   {"agreement", agreement},
                   {"claims", claims}},
                  file);
}

std::string yes_no(bool b) { return b ? "yes" : "**no**"; }

void write_step_table(std::ostream& md, const Study& study) {
  md << "## Step responses (S1-S3)\n\n"
     << "Metrics of the stepped signal; tracking errors and control effort from the step to the end.\n\n"
     << "| scenario | controller | rise [s] | settling [s] | overshoot [%] | steady-state error [m] | RMS error [m] "
        "| max error [m] | thrust effort RMS [N] | torque effort RMS [N m] | specification holds |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const StudyRun& r : study.runs) {
    if (!r.key.study->step || r.key.variant != Variant::nominal) continue;
    const CaseMetrics& m = r.metrics;
    md << "| " << r.key.study->id << " | " << r.key.controller << " | " << fmt(m.step->rise_time_s) << " | "
       << fmt(m.step->settling_time_s) << " | " << fmt(m.step->overshoot_percent) << " | "
       << fmt(m.step->steady_state_error) << " | " << fmt(m.tracking.rms_error) << " | " << fmt(m.tracking.max_error)
       << " | " << fmt(m.effort.thrust_rms_N) << " | " << fmt(m.effort.torque_rms_Nm) << " | " << yes_no(passed(r))
       << " |\n";
  }
}

void write_sine_table(std::ostream& md, const Study& study) {
  md << "\n## Attitude tracking (S4-S6)\n\n"
     << "Sine of 1 rad at 1 rad/s tracked directly, altitude held; errors over [2 s, 10 s].\n\n"
     << "| scenario | controller | RMS error [rad] | max error [rad] | torque effort RMS [N m] | specification holds "
        "|\n"
     << "|---|---|---|---|---|---|\n";
  for (const StudyRun& r : study.runs) {
    if (r.key.study->step) continue;
    md << "| " << r.key.study->id << " | " << r.key.controller << " | " << fmt(r.metrics.tracking.rms_error)
       << " | " << fmt(r.metrics.tracking.max_error) << " | " << fmt(r.metrics.effort.torque_rms_Nm) << " | "
       << yes_no(passed(r)) << " |\n";
  }
}

void write_robustness_table(std::ostream& md, const Study& study) {
  md << "\n## Robustness (S1-S3)\n\n"
     << "Steady-state error (mean |e| over the last second) must stay within 5 cm.\n\n"
     << "| scenario | controller | variant | steady-state error [m] | holds |\n|---|---|---|---|---|\n";
  for (const StudyRun& r : study.runs) {
    if (r.key.variant == Variant::nominal || r.key.variant == Variant::analytical || is_wind(r.key.variant)) continue;
    md << "| " << r.key.study->id << " | " << r.key.controller << " | " << label(r.key.variant) << " | "
       << fmt(r.metrics.step->steady_state_error) << " | " << yes_no(passed(r)) << " |\n";
  }
}

// Why the horizontal steps sit off in a steady wind: the closed form against the rows.
void write_wind_offset(std::ostream& md, const Study& study) {
  const Designs& d = study.designs;
  const StudyCase& s2 = kCases[1];
  md << "\nWhy the constant-wind and gust rows of S2 and S3 do not hold: neither of the paper's controllers has "
        "integral action (Eq. (42)'s PD and the T-S fuzzy both command a tilt proportional to the position error "
        "and its rate), so a steady wind w is held off by the error at which the position loop commands the tilt "
        "that balances its drag: tan(tilt) = D w / (m g) and tilt = kp e, so e = atan(D w / (m g)) / kp (D = "
     << fmt(d.airframe.linear_drag_kg_s.x()) << " kg/s, m = " << fmt(d.airframe.mass_kg) << " kg):\n\n"
     << "| controller | kp [rad/m] | wind [m/s] | e, closed form [m] | steady-state error, measured (S2) [m] |\n"
     << "|---|---|---|---|---|\n";
  for (const std::string_view controller : kControllers) {
    const double kp = controller == "pd" ? d.pd.x.kp : small_signal_kp(d.fuzzy.x);
    for (const auto& [variant, wind_m_s] : {std::pair{Variant::wind, kWindSpeed_m_s}, {Variant::gust, kGustSpeed_m_s}}) {
      md << "| " << controller << " | " << fmt(kp, 4) << " | " << fmt(wind_m_s) << " | "
         << fmt(wind_offset_m(d, kp, wind_m_s)) << " | "
         << fmt(find_run(study.runs, s2, controller, variant)->metrics.step->steady_state_error) << " |\n";
    }
  }
  md << "\nS1's altitude loop feeds m g forward and sees no horizontal drag, so its rows hold. Holding position in "
        "wind needs an integrator on the position error (this project's wind specifications are a user's, not the "
        "paper's, so the paper's controllers are kept as the paper gives them). The turbulence rows of S2 fail too "
        "(RMS error after 9 s "
     << fmt(find_run(study.runs, s2, "pd", Variant::turbulence)->metrics.disturbed.rms_error) << " m PD, "
     << fmt(find_run(study.runs, s2, "fuzzy", Variant::turbulence)->metrics.disturbed.rms_error)
     << " m fuzzy, against " << fmt(kTurbulenceRms_m) << " m); this report gives them no closed form.\n";
}

void write_wind_table(std::ostream& md, const Study& study) {
  md << "\n## Wind (S1-S3)\n\n"
     << "A constant 5 m/s wind, moderate Dryden turbulence (MIL-F-8785C low altitude, W20 = 30 knots) and a 3 m/s "
        "1 - cos gust (5 m at 5 m/s, from 9 s), along the case's axis (x for S1 and S2, y for S3). After 9 s every "
        "step has settled. Specifications: steady-state error within 25 cm in the constant wind and after the gust, "
        "the gust's peak deviation within 50 cm, and in turbulence an RMS error within 50 cm and a peak within 1.5 m.\n\n"
     << "| scenario | controller | variant | steady-state error [m] | RMS error after 9 s [m] | peak deviation after 9 s "
        "[m] | holds |\n|---|---|---|---|---|---|---|\n";
  for (const StudyRun& r : study.runs) {
    if (!is_wind(r.key.variant)) continue;
    md << "| " << r.key.study->id << " | " << r.key.controller << " | " << label(r.key.variant) << " | "
       << fmt(r.metrics.step->steady_state_error) << " | " << fmt(r.metrics.disturbed.rms_error) << " | "
       << fmt(r.metrics.disturbed.max_error) << " | " << yes_no(passed(r)) << " |\n";
  }
  write_wind_offset(md, study);
}

void write_agreement_table(std::ostream& md, const Study& study) {
  md << "\n## Bullet against the analytical backend (S1-S3)\n\n"
     << "The same scenario, controller and force model on both backends. A metric agrees within 5 %, or within "
        "its resolution (0.01 s, 0.1 %, 1 mm) when both are near zero.\n\n"
     << "| scenario | controller | metric | Bullet | analytical | agrees |\n|---|---|---|---|---|---|\n";
  for (const Agreement& a : study.agreement) {
    md << "| " << a.study->id << " | " << a.controller << " | " << a.metric << " | " << fmt(a.bullet, 4)
       << " | " << fmt(a.analytical, 4) << " | " << yes_no(a.agrees) << " |\n";
  }
}

std::size_t wind_rows(const Study& study) {
  return static_cast<std::size_t>(
      std::count_if(study.runs.begin(), study.runs.end(), [](const StudyRun& r) { return is_wind(r.key.variant); }));
}

std::size_t failing_wind_rows(const Study& study) {
  return static_cast<std::size_t>(std::count_if(study.runs.begin(), study.runs.end(), [](const StudyRun& r) {
    return is_wind(r.key.variant) && !passed(r);
  }));
}

void write_report_md(const Study& study, const fs::path& file) {
  std::ofstream md(file);
  md << "# The paper's simulation study, reproduced\n\n"
     << "Bhatia, Jiang and Zhen, Section 3: PD against T-S fuzzy on the Bullet backend, default airframe, noise off, "
        "1 kHz physics, 500 Hz control. Scenario files: `assets/scenarios/paper/`. Metric definitions: "
        "`docs/controllers.md`. Plots: `plots/`.\n\n"
     << "The paper's specifications hold: " << yes_no(study.all_specifications_hold)
     << " (every scenario's bounds, the robustness rows, and Bullet against the analytical backend).\n\n"
     << "This project's wind specifications hold: " << yes_no(study.wind_specifications_hold) << " ("
     << failing_wind_rows(study) << " of " << wind_rows(study)
     << " rows fail; they are a user's bounds, not the paper's; why: \"Wind\", below).\n\n";
  write_step_table(md, study);
  write_sine_table(md, study);
  write_robustness_table(md, study);
  write_wind_table(md, study);
  write_agreement_table(md, study);
  md << "\n## The paper's claims\n\n";
  for (const Claim& c : study.claims) {
    md << "- " << c.text << ": " << (c.holds ? "holds" : "**does not hold**") << " (" << c.evidence << ")"
       << (c.why.empty() ? "" : ". Why: " + c.why) << "\n";
  }
  if (!md) throw OutputError("cannot write " + file.string());
}

// --- Plots ----------------------------------------------------------------------------

std::span<const LogRow> trace_of(const StudyRun& r) { return r.report.vehicles.front().trace; }

void plot_case(const Study& study, const StudyCase& c, const fs::path& dir) {
  const StudyRun& pd = *find_run(study.runs, c, "pd", Variant::nominal);
  const StudyRun& fz = *find_run(study.runs, c, "fuzzy", Variant::nominal);
  const LabelledTrace runs[] = {{display_name(*default_controllers()->find("pd")), trace_of(pd)},
                                {display_name(*default_controllers()->find("fuzzy")), trace_of(fz)}};
  std::vector<PlotEvent> events = flight_events(pd.report, 0);
  for (PlotEvent& e : flight_events(fz.report, 0)) events.push_back(std::move(e));
  plot_signal_comparison(std::string(c.id) + " (paper Fig. " + std::to_string(c.figure) + "): " +
                             std::string(name_of(c.signal)) + " tracking, Bullet backend",
                         c.signal, runs, std::move(events), dir / (std::string(c.stem) + ".png"));
}

void write_plots(const Study& study, const fs::path& dir) {
  create_output_directory(dir);
  write_fuzzy_surface(dir);
  for (const StudyCase& c : kCases) plot_case(study, c, dir);
  const StudyRun& s2 = *find_run(study.runs, kCases[1], "pd", Variant::nominal);
  plot_rotor_speeds(s2.report.name + ": rotor speeds", trace_of(s2), flight_events(s2.report, 0),
                    dir / "s2_x_pd_rotors.png");
}

// --- Video ----------------------------------------------------------------------------

void write_video(const PaperOptions& options, const fs::path& file, std::ostream& log) {
  const Scenario s2 = load_scenario(options.scenario_dir / "s2_x_pd.yaml");
  VideoOptions video;
  video.camera = load_camera_preset(asset_path("cameras/chase_720p.yaml"));
  video.scenario_name = s2.name;
  video.controller_name = s2.pilots.front().controller_display;
  video.end_s = s2.duration_s;
  VideoRecorder film(*s2.model, file, video);
  RunRequest request;
  request.stop_flag = options.stop_flag;
  request.observers = {&film};
  run_scenario(s2, request);
  film.close();
  log << "paper: video " << file.string() << " (" << film.frames() << " frames)\n";
}

}  // namespace

// The altitude controller's control surface (the paper's Fig. 6): Table 1's output over
// the error and the climb rate, as CSV and as a surface plot.
void write_fuzzy_surface(const fs::path& dir) {
  const AirframeParams airframe = luukkonen2011();
  const FuzzyConfig config = load_fuzzy_config(asset_path("rules/fuzzy.yaml"), airframe, 9.81);
  const GridAxis error{-6.0, 6.0, 49}, rate{-10.0, 10.0, 49};
  std::ofstream csv(dir / "fuzzy_z_surface.csv");
  write_control_surface_csv(csv, config.z, error, rate);
  if (!csv) throw OutputError("cannot write " + (dir / "fuzzy_z_surface.csv").string());
  SurfaceFigure f;
  f.title = "T-S fuzzy altitude controller: Table 1 output (paper Fig. 6)";
  f.x_label = "e_z [m]";
  f.y_label = "dz/dt [m/s]";
  f.z_label = "rule output [table scale]";
  const auto grid = [](const GridAxis& a, int i) { return a.min + (a.max - a.min) * i / (a.samples - 1); };
  for (int i = 0; i < error.samples; ++i) f.x.push_back(grid(error, i));
  for (int j = 0; j < rate.samples; ++j) f.y.push_back(grid(rate, j));
  for (double e : f.x) {
    for (double r : f.y) f.z.push_back(rule_output(config.z, e, r));
  }
  render_surface(f, dir / "fuzzy_z_surface.png");
}

int run_paper_study(const PaperOptions& options, std::ostream& log) {
  std::vector<Scenario> scenarios;
  std::vector<RunKey> keys;
  add_runs(options, scenarios, keys);
  create_output_directory(options.out_dir);
  log << "paper: " << scenarios.size() << " runs on " << options.jobs << " thread(s)\n";

  std::vector<CaseMonitor> monitors;
  for (std::size_t i = 0; i < scenarios.size(); ++i) monitors.emplace_back(*keys[i].study, scenarios[i]);
  SuiteOptions suite;
  suite.jobs = options.jobs;
  suite.out_dir = options.out_dir / "runs";
  suite.stop_flag = options.stop_flag;
  suite.trace = true;
  suite.prepare = [&](std::size_t i, RunRequest& request) { request.row_sinks.push_back(&monitors[i]); };
  std::vector<SuiteEntry> entries = run_suite(scenarios, suite);

  Study study;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (!entries[i].report) throw std::runtime_error(entries[i].file.string() + ": " + entries[i].error);
    RunReport& report = *entries[i].report;
    if (report.outcome == Outcome::interrupted) return exit_code(report.outcome, report.stop_signal);
    study.runs.push_back({keys[i], std::move(report), monitors[i].result()});
  }
  study.agreement = agreements(study.runs);
  study.claims = claims(study.runs, study.designs);
  const auto holds = [](bool wind) {
    return [wind](const StudyRun& r) { return is_wind(r.key.variant) != wind || passed(r); };
  };
  study.all_specifications_hold =
      std::all_of(study.runs.begin(), study.runs.end(), holds(false)) &&
      std::all_of(study.agreement.begin(), study.agreement.end(), [](const Agreement& a) { return a.agrees; });
  study.wind_specifications_hold = std::all_of(study.runs.begin(), study.runs.end(), holds(true));

  write_report_md(study, options.out_dir / "report.md");
  write_report_json(study, options.out_dir / "report.json");
  log << "paper: report " << (options.out_dir / "report.md").string() << " and report.json\n";
  if (options.plots) {
    write_plots(study, options.out_dir / "plots");
    log << "paper: plots in " << (options.out_dir / "plots").string() << "\n";
  }
  if (options.video) write_video(options, options.out_dir / "s2_x_pd.mp4", log);
  for (const Claim& c : study.claims)
    log << "  " << (c.holds ? "holds:         " : "does not hold: ") << c.text << "\n";
  log << "paper: this project's wind specifications hold: " << (study.wind_specifications_hold ? "yes" : "no") << "\n";
  log << "paper: the paper's specifications hold: " << (study.all_specifications_hold ? "yes" : "no") << "\n";
  return study.all_specifications_hold ? 0 : 1;
}

}  // namespace quadsim
