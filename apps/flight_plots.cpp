#include "apps/flight_plots.hpp"

#include "apps/expectations.hpp"

namespace quadsim {

namespace {
constexpr std::size_t kPlotEvery = 10;  // 100 Hz from a 1 kHz log: plenty for a figure
}  // namespace

PlotSeries signal_plot_series(std::span<const LogRow> log, TrackedSignal signal, bool reference, std::string title) {
  const SignalSeries full = signal_series(log, signal);
  PlotSeries s{std::move(title), {}, {}, reference};
  for (std::size_t i = 0; i < full.t_s.size(); i += kPlotEvery) {
    s.x.push_back(full.t_s[i]);
    s.y.push_back(reference ? full.reference[i] : full.actual[i]);
  }
  return s;
}

void plot_rotor_speeds(const std::string& title, std::span<const LogRow> log, const std::filesystem::path& png) {
  PlotPanel panel{"rotor speed [rad/s]", {}};
  for (int k = 0; k < 4; ++k) {
    PlotSeries s{std::string("w").append(std::to_string(k + 1)), {}, {}, false};
    for (std::size_t i = 0; i < log.size(); i += kPlotEvery) {
      s.x.push_back(log[i].t_s);
      s.y.push_back(log[i].w_rad_s[k]);
    }
    panel.series.push_back(std::move(s));
  }
  Figure f;
  f.title = title;
  f.panels = {panel};
  render_figure(f, png);
}

void plot_flight(const std::string& name, std::span<const LogRow> log, const std::filesystem::path& dir) {
  const std::pair<TrackedSignal, const char*> signals[] = {
      {TrackedSignal::x, "x [m]"},       {TrackedSignal::y, "y [m]"},           {TrackedSignal::z, "z [m]"},
      {TrackedSignal::phi, "phi [rad]"}, {TrackedSignal::theta, "theta [rad]"}, {TrackedSignal::psi, "psi [rad]"}};
  Figure f;
  f.title = std::string(name).append(": reference and actual");
  f.panel_height_px = 200;
  for (const auto& [signal, label] : signals) {
    f.panels.push_back(
        {label,
         {signal_plot_series(log, signal, true, "reference"), signal_plot_series(log, signal, false, "actual")}});
  }
  render_figure(f, dir / "tracking.png");
  plot_rotor_speeds(std::string(name).append(": rotor speeds"), log, dir / "rotors.png");
}

}  // namespace quadsim
