#pragma once
// `quadsim paper`: the paper's simulation study (Section 3) on the Bullet backend, PD
// against T-S fuzzy. It runs the scenario files in assets/scenarios/paper/ (S1-S6 per
// controller, each with its specification as expectations), then for S1-S3 three
// robustness runs (sensor noise on, controller mass -20 % and +20 %), three wind runs
// (5 m/s wind, moderate turbulence, a 3 m/s gust; their specifications reported apart
// from the paper's) and the same scenario on the analytical backend. It writes report.md, report.json, the plots of
// Figs. 7-12, and with `video` a 720p MP4 of S2 (PD).

#include <filesystem>
#include <ostream>

#include "quadsim/engine/input.hpp"
#include "quadsim/world/assets.hpp"

namespace quadsim {

struct PaperOptions {
  std::filesystem::path out_dir = "quadsim-out";                       // report, plots, runs/, video
  std::filesystem::path scenario_dir = asset_path("scenarios/paper");  // s1_altitude_pd.yaml, ...
  int jobs = 1;                                                        // runs at once
  bool video = false;                                                  // also s2_x_pd.mp4
  bool plots = true;                                                   // the PNG figures (gnuplot)
  const StopFlag* stop_flag = nullptr;                        // SIGINT, SIGTERM, SIGHUP
};

// Runs the study and writes its outputs; `log` gets one line per stage and the claims.
// Returns ExitCode::ok when every specification holds, failed when one does not,
// interrupted if interrupted (scenario/run/exit_codes.hpp).
// Throws ScenarioError for a bad scenario file and OutputError / PlotError / RenderError
// for outputs that cannot be written.
int run_paper_study(const PaperOptions& options, std::ostream& log);

// fuzzy_z_surface.csv and fuzzy_z_surface.png in dir: the T-S altitude controller's
// output over the height error and the climb rate (the paper's Fig. 6).
void write_fuzzy_surface(const std::filesystem::path& dir);

}  // namespace quadsim
