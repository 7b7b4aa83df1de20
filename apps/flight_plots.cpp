#include "apps/flight_plots.hpp"

#include <cmath>
#include <optional>

#include "quadsim/controllers/cascade.hpp"
#include "quadsim/scenario/run/monitors.hpp"

namespace quadsim {

namespace {
constexpr double kMinPositionSpan_m = 0.01;
constexpr double kMinAngleSpan_rad = 0.01;
constexpr double kMinRotorSpan_rad_s = 1.0;
}  // namespace

PlotSeries signal_plot_series(std::span<const LogRow> rows, TrackedSignal signal, bool reference, std::string title) {
  PlotSeries s{std::move(title), {}, {}, reference};
  for (const LogRow& row : rows) {
    const SignalSample x = signal_sample(row, signal);
    s.x.push_back(x.t_s);
    s.y.push_back(reference ? x.reference : x.actual);
  }
  return s;
}

double min_tracking_span(TrackedSignal signal) {
  return static_cast<int>(signal) < 3 ? kMinPositionSpan_m : kMinAngleSpan_rad;
}

// What the controller's outer loops asked the attitude loops for (axis 0, 1, 2: phi,
// theta, psi), if it said (NaN otherwise: open loop, a controller without a cascade).
std::optional<PlotSeries> commanded_series(std::span<const LogRow> rows, int axis) {
  PlotSeries s{"commanded", {}, {}, true};
  bool any = false;
  for (const LogRow& row : rows) {
    s.x.push_back(row.t_s);
    s.y.push_back(row.commanded.eta_rad[axis]);
    any = any || std::isfinite(s.y.back());
  }
  return any ? std::optional(std::move(s)) : std::nullopt;
}

void plot_rotor_speeds(const std::string& title, std::span<const LogRow> rows, const std::filesystem::path& png) {
  PlotPanel panel{"rotor speed [rad/s]", {}, kMinRotorSpan_rad_s};
  for (int k = 0; k < 4; ++k) {
    PlotSeries s{std::string("w").append(std::to_string(k + 1)), {}, {}, false};
    for (const LogRow& row : rows) {
      s.x.push_back(row.t_s);
      s.y.push_back(row.w_rad_s[k]);
    }
    panel.series.push_back(std::move(s));
  }
  Figure f;
  f.title = title;
  f.panels = {panel};
  render_figure(f, png);
}

// estimate.png: the estimate's error against the truth and the filter's three-sigma
// bounds, per position axis and Euler angle (the angles' bounds are the body rotation
// vector's, close to the angles' own at the tilts flown): a consistent filter keeps the
// error inside them. Nothing for a vehicle not on the estimate.
void plot_estimate(const std::string& title, std::span<const LogRow> rows, const std::filesystem::path& png) {
  if (rows.empty() || !rows.front().estimate) return;
  const char* labels[] = {"x error [m]", "y error [m]", "z error [m]", "phi error [rad]", "theta error [rad]",
                          "psi error [rad]"};
  Figure f;
  f.title = title;
  f.panel_height_px = 200;
  for (int k = 0; k < 6; ++k) {
    const bool angle = k >= 3;
    const int sigma = angle ? k + 3 : k;  // three_sigma holds p, v, then the rotation vector
    PlotSeries error{"estimate - truth", {}, {}, false};
    PlotSeries upper{"+3 sigma", {}, {}, true}, lower{"-3 sigma", {}, {}, true};
    for (const LogRow& row : rows) {
      const double e = angle ? wrap_angle(row.estimate->eta[k - 3] - row.eta[k - 3]) : row.estimate->p_W[k] - row.state.p_W[k];
      for (PlotSeries* s : {&error, &upper, &lower}) s->x.push_back(row.t_s);
      error.y.push_back(e);
      upper.y.push_back(row.estimate->three_sigma[sigma]);
      lower.y.push_back(-row.estimate->three_sigma[sigma]);
    }
    f.panels.push_back({labels[k], {error, upper, lower}, angle ? kMinAngleSpan_rad : kMinPositionSpan_m});
  }
  render_figure(f, png);
}

void plot_flight(const std::string& name, std::span<const LogRow> rows, const std::filesystem::path& dir,
                 const std::string& suffix) {
  const std::pair<TrackedSignal, const char*> signals[] = {
      {TrackedSignal::x, "x [m]"},       {TrackedSignal::y, "y [m]"},           {TrackedSignal::z, "z [m]"},
      {TrackedSignal::phi, "phi [rad]"}, {TrackedSignal::theta, "theta [rad]"}, {TrackedSignal::psi, "psi [rad]"}};
  Figure f;
  f.title = std::string(name).append(": reference and actual");
  f.panel_height_px = 200;
  for (const auto& [signal, label] : signals) {
    PlotPanel panel{label,
                    {signal_plot_series(rows, signal, true, "reference"), signal_plot_series(rows, signal, false, "actual")},
                    min_tracking_span(signal)};
    const int axis = static_cast<int>(signal) - static_cast<int>(TrackedSignal::phi);
    if (axis >= 0) {
      if (std::optional<PlotSeries> commanded = commanded_series(rows, axis)) panel.series.push_back(std::move(*commanded));
    }
    f.panels.push_back(std::move(panel));
  }
  render_figure(f, dir / ("tracking" + suffix + ".png"));
  plot_rotor_speeds(std::string(name).append(": rotor speeds"), rows, dir / ("rotors" + suffix + ".png"));
  plot_estimate(std::string(name).append(": the estimate's error and its three-sigma bounds"), rows,
                dir / ("estimate" + suffix + ".png"));
}

}  // namespace quadsim
