#include "apps/flight_plots.hpp"

#include <cmath>
#include <map>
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
  PlotSeries s{std::move(title), {}, {}, reference ? SeriesStyle::reference : SeriesStyle::response};
  for (const LogRow& row : rows) {
    const SignalSample x = signal_sample(row, signal);
    s.x.push_back(x.t_s);
    s.y.push_back(reference ? x.reference : x.actual);
  }
  return s;
}

std::string signal_axis_label(TrackedSignal signal) {
  return std::string(name_of(signal)) + " [" + std::string(unit_of(signal)) + "]";
}

double min_tracking_span(TrackedSignal signal) {
  return unit_of(signal) == "m" ? kMinPositionSpan_m : kMinAngleSpan_rad;
}

// What the controller's outer loops asked the attitude loops for (axis 0, 1, 2: phi,
// theta, psi), if it said (NaN otherwise: open loop, a controller without a cascade).
std::optional<PlotSeries> commanded_series(std::span<const LogRow> rows, int axis) {
  PlotSeries s{"commanded", {}, {}, SeriesStyle::reference};
  bool any = false;
  for (const LogRow& row : rows) {
    s.x.push_back(row.t_s);
    s.y.push_back(row.commanded.eta_rad[axis]);
    any = any || std::isfinite(s.y.back());
  }
  return any ? std::optional(std::move(s)) : std::nullopt;
}

void plot_signal_comparison(const std::string& title, TrackedSignal signal, std::span<const LabelledTrace> runs,
                            std::vector<PlotEvent> events, const std::filesystem::path& png) {
  PlotPanel panel{signal_axis_label(signal), {signal_plot_series(runs.front().rows, signal, true, "reference")}, min_tracking_span(signal)};
  for (const LabelledTrace& run : runs) panel.series.push_back(signal_plot_series(run.rows, signal, false, run.label));
  Figure f;
  f.title = title;
  f.panels = {panel};
  f.events = std::move(events);
  render_figure(f, png);
}

// "rotor_1 / ground", or between vehicles "rotor_1 / b:arm_2" from either one's side.
std::string contact_label(const RunReport& run, const ContactEvent& e, int vehicle) {
  if (e.vehicle == vehicle) return e.part + " / " + e.other + (e.other_part.empty() ? "" : ":" + e.other_part);
  return e.other_part + " / " + run.vehicles[static_cast<std::size_t>(e.vehicle)].name + ":" + e.part;
}

std::vector<PlotEvent> flight_events(const RunReport& run, int vehicle) {
  constexpr double kRemarkAfter_s = 1.0;
  std::vector<PlotEvent> out;
  std::map<std::string, double> last_mark_s;
  for (const ContactEvent& e : run.contacts) {
    if (out.size() == kMaxMarkedContacts) break;
    if (e.phase != ContactPhase::begin || (e.vehicle != vehicle && e.other_vehicle != vehicle)) continue;
    std::string label = contact_label(run, e, vehicle);
    const auto last = last_mark_s.find(label);
    if (last != last_mark_s.end() && e.t_s - last->second < kRemarkAfter_s) continue;
    last_mark_s[label] = e.t_s;
    out.push_back({e.t_s, std::move(label)});
  }
  for (const FaultReport& f : run.faults) {  // where each of this vehicle's faults began
    if (f.state.began_s && f.vehicle == run.vehicles[static_cast<std::size_t>(vehicle)].name) {
      out.push_back({*f.state.began_s, f.label});
    }
  }
  if (ended_early(run.outcome)) out.push_back({run.status.t_s, std::string(name_of(run.outcome))});
  if (run.status.reason == StopReason::battery_depleted) out.push_back({run.status.t_s, "battery_depleted"});
  return out;
}

void plot_rotor_speeds(const std::string& title, std::span<const LogRow> rows, std::vector<PlotEvent> events,
                       const std::filesystem::path& png) {
  PlotPanel panel{"rotor speed [rad/s]", {}, kMinRotorSpan_rad_s};
  for (int k = 0; k < 4; ++k) {
    PlotSeries s{std::string("w").append(std::to_string(k + 1)), {}, {}};
    for (const LogRow& row : rows) {
      s.x.push_back(row.t_s);
      s.y.push_back(row.w_rad_s[k]);
    }
    panel.series.push_back(std::move(s));
  }
  Figure f;
  f.title = title;
  f.panels = {panel};
  f.events = std::move(events);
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
    PlotSeries error{"estimate - truth", {}, {}};
    PlotSeries bounds{"+/-3 sigma", {}, {}, SeriesStyle::reference};  // +3 sigma, a break, -3 sigma
    for (const LogRow& row : rows) {
      const double e = angle ? wrap_angle(row.estimate->eta[k - 3] - row.eta[k - 3]) : row.estimate->p_W[k] - row.state.p_W[k];
      error.x.push_back(row.t_s);
      error.y.push_back(e);
      bounds.x.push_back(row.t_s);
      bounds.y.push_back(row.estimate->three_sigma[sigma]);
    }
    bounds.x.push_back(rows.back().t_s);
    bounds.y.push_back(std::nan(""));
    for (const LogRow& row : rows) {
      bounds.x.push_back(row.t_s);
      bounds.y.push_back(-row.estimate->three_sigma[sigma]);
    }
    f.panels.push_back({labels[k], {error, bounds}, angle ? kMinAngleSpan_rad : kMinPositionSpan_m});
  }
  render_figure(f, png);
}

void plot_power(const std::string& title, std::span<const LogRow> rows, std::vector<PlotEvent> events,
                const std::filesystem::path& png) {
  const auto series = [&rows](std::string label, auto value) {
    PlotSeries s{std::move(label), {}, {}};
    for (const LogRow& row : rows) {
      s.x.push_back(row.t_s);
      s.y.push_back(value(row.power));
    }
    return s;
  };
  PlotPanel throttle{"ESC throttle [-]", {}, 0.01};
  for (int k = 0; k < 4; ++k) {
    throttle.series.push_back(series(std::string("u").append(std::to_string(k + 1)), [k](const PowerState& p) { return p.throttle[k]; }));
  }
  Figure f;
  f.title = title;
  f.panel_height_px = 200;
  f.panels = {{"battery voltage [V]", {series("loaded", [](const PowerState& p) { return p.supply_V; })}, 0.01},
              {"battery current [A]", {series("drawn", [](const PowerState& p) { return p.current_A; })}, 0.01},
              {"state of charge [-]", {series("soc", [](const PowerState& p) { return p.battery.soc; })}, 0.01},
              throttle};
  f.events = std::move(events);
  render_figure(f, png);
}

void plot_flight(const std::string& name, std::span<const LogRow> rows, const std::vector<PlotEvent>& events,
                 const std::filesystem::path& dir, const std::string& suffix) {
  Figure f;
  f.title = std::string(name).append(": reference and actual");
  f.panel_height_px = 200;
  for (const TrackedSignal signal : {TrackedSignal::x, TrackedSignal::y, TrackedSignal::z, TrackedSignal::phi,
                                     TrackedSignal::theta, TrackedSignal::psi}) {
    PlotPanel panel{signal_axis_label(signal),
                    {signal_plot_series(rows, signal, true, "reference"), signal_plot_series(rows, signal, false, "actual")},
                    min_tracking_span(signal)};
    const int axis = static_cast<int>(signal) - static_cast<int>(TrackedSignal::phi);
    if (axis >= 0) {
      if (std::optional<PlotSeries> commanded = commanded_series(rows, axis)) panel.series.push_back(std::move(*commanded));
    }
    f.panels.push_back(std::move(panel));
  }
  f.events = events;
  render_figure(f, dir / ("tracking" + suffix + ".png"));
  plot_rotor_speeds(std::string(name).append(": rotor speeds"), rows, events, dir / ("rotors" + suffix + ".png"));
  plot_estimate(std::string(name).append(": the estimate's error and its three-sigma bounds"), rows,
                dir / ("estimate" + suffix + ".png"));
}

}  // namespace quadsim
