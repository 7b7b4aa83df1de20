#pragma once
// The plots of one flight, drawn from its log: reference against actual for the six
// feedback signals (like the paper's Figs. 7-12), and the rotor speeds.

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "apps/plot.hpp"
#include "engine/scenario.hpp"
#include "engine/sim.hpp"

namespace quadsim {

// One signal of the log (every plot_every-th row): the reference (dashed) or the actual value.
PlotSeries signal_plot_series(std::span<const LogRow> log, TrackedSignal signal, bool reference, std::string title);

// rotors.png: w1..w4 over time.
void plot_rotor_speeds(const std::string& title, std::span<const LogRow> log, const std::filesystem::path& png);

// tracking.png (x, y, z, phi, theta, psi against their references) and rotors.png in dir.
void plot_flight(const std::string& name, std::span<const LogRow> log, const std::filesystem::path& dir);

}  // namespace quadsim
