#include "apps/fit.hpp"

#include <iomanip>
#include <sstream>

#include "apps/plot.hpp"
#include "quadsim/scenario/run/exit_codes.hpp"

namespace quadsim {

namespace {

std::string percent_change(const identification::FittedValue& v) {
  if (v.base == 0.0) return "";
  std::ostringstream s;
  s << std::showpos << std::fixed << std::setprecision(2) << 100.0 * (v.fitted / v.base - 1.0) << " %";
  return s.str();
}

void print_report(std::ostream& out, const FitRequest& request, const FitReport& report) {
  const identification::FitResult& r = report.result;
  out << "fit of " << request.base_name << " to " << request.log.string() << ": " << report.training_rows
      << " rows fitted, " << report.held_out_rows << " held out from t = " << report.held_out_from_s << " s";
  const auto stage = [&](const identification::FitStage& s, double window_s, const char* name) {
    if (s.windows > 0) out << "; " << name << " " << s.windows << " windows of " << window_s << " s, " << s.iterations << " iterations";
  };
  stage(r.equation_error, request.settings.window_s, "equation error");
  stage(r.refinement, request.settings.refine_window_s, "refinement");
  const bool refined = r.refinement.windows > 0;  // then the first stage's estimates too
  out << '\n' << std::left << std::setw(28) << "parameter" << std::setw(14) << "base";
  if (refined) out << std::setw(16) << "equation error";
  out << std::setw(14) << "fitted" << std::setw(14) << "std error" << "change\n";
  for (const identification::FittedValue& v : r.values) {
    out << std::setw(28) << v.key << std::setw(14) << v.base;
    if (refined) out << std::setw(16) << v.equation_error;
    out << std::setw(14) << v.fitted << std::setw(14) << v.std_error << percent_change(v) << '\n';
  }
  out << "held-out prediction error (the logged rotor speeds, from each window's first logged state)\n"
      << std::setw(10) << "window" << std::setw(10) << "windows" << std::setw(28) << "position RMS [m] base"
      << std::setw(14) << "fitted" << std::setw(28) << "attitude RMS [deg] base" << "fitted\n";
  for (const PredictionComparison& p : report.predictions) {
    std::ostringstream window;
    window << p.base.window_s << " s";
    out << std::setw(10) << window.str() << std::setw(10) << p.base.windows.size() << std::setw(28)
        << p.base.position_rms_m << std::setw(14) << p.fitted.position_rms_m << std::setw(28) << p.base.attitude_rms_deg
        << p.fitted.attitude_rms_deg << '\n';
  }
}

// The 1 s windows' errors at their ends, base against fitted.
void plot(const FitRequest& request, const FitReport& report, const std::filesystem::path& file) {
  const PredictionComparison& p = report.predictions[1];
  const auto panel = [&](const char* label, double identification::WindowError::*field) {
    PlotSeries base{"base " + request.base_name, {}, {}}, fitted{"fitted", {}, {}};
    for (std::size_t i = 0; i < p.base.windows.size(); ++i) {
      base.x.push_back(p.base.windows[i].t0_s);
      base.y.push_back(p.base.windows[i].*field);
      fitted.x.push_back(p.fitted.windows[i].t0_s);
      fitted.y.push_back(p.fitted.windows[i].*field);
    }
    return PlotPanel{label, {base, fitted}};
  };
  Figure f;
  f.title = "fit to " + request.log.filename().string() + ": held-out prediction error after " +
            std::to_string(static_cast<int>(p.base.window_s)) + " s";
  f.x_label = "window start t [s]";
  f.panels = {panel("position [m]", &identification::WindowError::position_m),
              panel("attitude [deg]", &identification::WindowError::attitude_deg)};
  render_figure(f, file);
}

}  // namespace

int fit_command(const FitRequest& request, const std::filesystem::path& out_dir, bool plots, std::ostream& out) {
  const FitReport report = fit_flight_log(request);
  write_fit_outputs(request, report, out_dir);
  print_report(out, request, report);
  if (plots) plot(request, report, out_dir / "fit.png");
  out << "wrote in " << out_dir.string() << ": airframe.yaml, fit.json, prediction.csv" << (plots ? ", fit.png" : "")
      << '\n';
  return code(ExitCode::ok);
}

}  // namespace quadsim
