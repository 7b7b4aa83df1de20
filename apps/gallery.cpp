#include "apps/gallery.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "apps/compare.hpp"
#include "apps/fit.hpp"
#include "apps/flight_plots.hpp"
#include "apps/paper.hpp"
#include "apps/sweep_outputs.hpp"
#include "quadsim/scenario/batch/sweep.hpp"
#include "quadsim/scenario/config/controller_registry.hpp"
#include "quadsim/scenario/run/exit_codes.hpp"
#include "quadsim/scenario/video/camera_preset.hpp"
#include "quadsim/scenario/video/video_recorder.hpp"
#include "quadsim/world/assets.hpp"
#include "quadsim/world/output_file.hpp"

namespace quadsim {

namespace fs = std::filesystem;

namespace {

// The swarm frame: the four vehicles of swarm/swap_corners mid-swap, each with its ground
// marker, the followed one's set-point ring, and the HUD in a corner clear of them.
constexpr double kSwarmFrame_s = 7.0;
// The 5 m frame: S2 mid-step at 5 m, where the sun's shadow and the ground below are out
// of the chase camera's picture.
constexpr double kHighFrame_s = 4.0;
// Frames are taken at this rate (the chase camera's lag is exact for any frame step).
constexpr int kFrameRate_fps = 10;
// The sweep's samples: s1_robustness's two bases, 100 each, with passes and failures.
constexpr std::uint64_t kSweepSamples = 200;
// Presets wider than this are drawn at half size, to keep the repository small.
constexpr int kMaxFrameWidth_px = 640;

struct Item {
  std::string file;     // in DIR/gallery/
  std::string caption;  // what to look for
};

class Gallery {
 public:
  Gallery(fs::path dir, const StopFlag* stop_flag, std::ostream& log)
      : images_(dir / "gallery"), work_(images_ / ".work"), stop_flag_(stop_flag), log_(log) {
    create_output_directory(images_);
    for (const fs::directory_entry& e : fs::directory_iterator(images_)) {
      if (e.path().extension() == ".png") fs::remove(e.path());
    }
    fs::remove_all(work_);
    create_output_directory(work_);
  }
  ~Gallery() {
    std::error_code ignored;
    fs::remove_all(work_, ignored);
  }

  bool stopped() const { return stop_flag_ && stop_flag_->load() != 0; }

  RunReport run(const Scenario& s, std::vector<Observer*> observers = {}) const {
    RunRequest request;
    request.stop_flag = stop_flag_;
    request.trace = true;
    request.observers = std::move(observers);
    return run_scenario(s, request);
  }

  // A figure drawn into the work folder as `made`, kept under `file`.
  void keep(const fs::path& made, const std::string& file, std::string caption) {
    fs::copy_file(made, images_ / file, fs::copy_options::overwrite_existing);
    log_ << "gallery: " << (images_ / file).string() << '\n';
    figures_.push_back({file, std::move(caption)});
  }
  // A video frame written as `file`.
  void add_frame(const std::string& file, std::string caption) {
    log_ << "gallery: " << (images_ / file).string() << '\n';
    frames_.push_back({file, std::move(caption)});
  }

  const StopFlag* stop_flag() const { return stop_flag_; }
  const fs::path& work() const { return work_; }
  const fs::path& images() const { return images_; }
  const std::vector<Item>& figures() const { return figures_; }
  const std::vector<Item>& frames() const { return frames_; }

 private:
  fs::path images_, work_;
  const StopFlag* stop_flag_;
  std::ostream& log_;
  std::vector<Item> figures_, frames_;
};

Scenario shipped(const std::string& name) { return load_scenario(asset_path("scenarios/" + name)); }

void flight_figures(Gallery& g) {
  const Scenario pole = shipped("collision/pole.yaml");
  const RunReport r = g.run(pole);
  plot_flight(pole.name, r.vehicles.front().trace, flight_events(r, 0), g.work(), "_pole");
  g.keep(g.work() / "tracking_pole.png", "tracking_pole.png",
         "`quadsim run collision/pole.yaml`: each signal against its reference (black, dashed, drawn over the "
         "response) and the commanded attitude (grey, dotted); the red line marks rotor_4 touching the pole. The "
         "panels share their left edge, the legend sits outside them, the time axis ends at the run's end.");
  g.keep(g.work() / "rotors_pole.png", "rotors_pole.png", "Its rotor speeds, with the same contact marked.");
}

void paper_figure(Gallery& g) {
  const Scenario pd = shipped("paper/s4_pitch_pd.yaml"), fuzzy = shipped("paper/s4_pitch_fuzzy.yaml");
  const RunReport pd_run = g.run(pd), fuzzy_run = g.run(fuzzy);
  const LabelledTrace runs[] = {{pd.pilots.front().controller_display, pd_run.vehicles.front().trace},
                                {fuzzy.pilots.front().controller_display, fuzzy_run.vehicles.front().trace}};
  plot_signal_comparison("S4 (paper Fig. 10): theta tracking, Bullet backend", TrackedSignal::theta, runs, flight_events(pd_run, 0), g.work() / "paper_s4_pitch.png");
  g.keep(g.work() / "paper_s4_pitch.png", "paper_s4_pitch.png",
         "`quadsim paper`'s figures (S1-S6, the paper's Figs. 7-12): PD and T-S fuzzy on one scenario, the "
         "reference drawn last so that it shows where both track it.");
}

void estimate_figure(Gallery& g) {
  const Scenario s = shipped("stack/figure_eight_ekf.yaml");
  const RunReport r = g.run(s);
  plot_estimate(s.name + ": the estimate's error and its three-sigma bounds", r.vehicles.front().trace,
                g.work() / "estimate.png");
  g.keep(g.work() / "estimate.png", "estimate_figure_eight.png",
         "A vehicle flown on its filter's estimate (`measurement: estimate`): the error and the filter's "
         "+/-3 sigma bounds per axis.");
}

void power_figure(Gallery& g) {
  const Scenario s = shipped("vehicles/crazyflie2_endurance.yaml");
  const RunReport r = g.run(s);
  plot_power(s.name + ": battery and ESCs", r.vehicles.front().trace, flight_events(r, 0), g.work() / "power.png");
  g.keep(g.work() / "power.png", "power_crazyflie2_endurance.png",
         "A Crazyflie hovering on its 250 mAh cell until it is spent (docs/propulsion.md): the loaded voltage "
         "sags, the current rises at constant power, and the ESCs' throttle for the same hover speed rises, "
         "until the firmware's 3.0 V cut-off stops the run at 418 s.");
}

void sweep_figures(Gallery& g) {
  SweepLoadOptions load;
  load.samples = kSweepSamples;
  const SweepSpec spec = load_sweep(asset_path("sweeps/s1_robustness.yaml"), load);
  SweepRunOptions options;
  options.jobs = 2;  // the same results for any number (docs/sweeps.md)
  options.stop_flag = g.stop_flag();
  const std::vector<SampleResult> results = run_sweep(spec, options);
  plot_sweep(spec, results, g.work() / "sweep");
  g.keep(g.work() / "sweep" / "pass_fail.png", "sweep_pass_fail.png",
         "`quadsim sweep sweeps/s1_robustness.yaml --samples 200`: the two varied keys that best separate passes "
         "from failures, each axis named and valued as samples.csv holds it (a scale or an offset applied).");
  g.keep(g.work() / "sweep" / "hist_z_rms_error.png", "sweep_hist_z_rms_error.png",
         "One of its histograms (one per metric): the RMS altitude error of the samples.");
}

void compare_figure(Gallery& g) {
  std::ostringstream table;
  compare_command(shipped("hover.yaml"), g.work() / "compare", true, table);
  g.keep(g.work() / "compare" / "deviation.png", "deviation_hover.png",
         "`quadsim compare hover.yaml`: Bullet against the analytical model, the deviation of each quantity.");
}

void fit_figure(Gallery& g) {
  const Scenario s = shipped("fit/x500_excitation.yaml");
  RunRequest request;
  request.out_dir = g.work() / "fit_log";
  request.stop_flag = g.stop_flag();
  run_scenario(s, request);
  FitRequest fit;
  fit.log = g.work() / "fit_log" / "telemetry.csv";
  fit.base_name = "x500";
  fit.base = base_airframe(fit.base_name);
  fit.settings.fit = {identification::FitParameter::k_thrust, identification::FitParameter::k_torque,
                      identification::FitParameter::inertia, identification::FitParameter::drag};
  std::ostringstream table;
  fit_command(fit, g.work() / "fit", true, table);
  g.keep(g.work() / "fit" / "fit.png", "fit_x500_excitation.png",
         "`quadsim fit telemetry.csv --airframe x500 --fit k_thrust,k_torque,inertia,drag` on fit/x500_excitation's "
         "own telemetry (docs/fit.md): over the held-out last 30 %, each 1 s window integrated from its first "
         "logged state with the logged rotor speeds, the x500 preset against the fitted airframe.");
}

void surface_figure(Gallery& g) {
  write_fuzzy_surface(g.work());
  g.keep(g.work() / "fuzzy_z_surface.png", "fuzzy_z_surface.png",
         "The T-S altitude controller's output over the height error and the climb rate (the paper's Fig. 6).");
}

// The preset at most kMaxFrameWidth_px wide, its field of view kept.
CameraSpec gallery_camera(const fs::path& preset) {
  CameraSpec camera = load_camera_preset(preset);
  if (camera.intrinsics.width_px > kMaxFrameWidth_px) {
    camera.intrinsics.width_px /= 2;
    camera.intrinsics.height_px /= 2;
  }
  return camera;
}

// The frame at t_s of scenario s through the preset, as the video would show it.
void frame(Gallery& g, const std::string& scenario, double t_s, const fs::path& preset, const std::string& file,
           std::string caption) {
  Scenario s = shipped(scenario);
  s.duration_s = std::min(s.duration_s, t_s + 0.5);
  VideoOptions video;
  video.camera = gallery_camera(preset);
  video.fps = kFrameRate_fps;
  video.scenario_name = s.name;
  video.controller_name = s.pilots.front().controller_display;
  video.end_s = t_s;
  video.poster_png = g.images() / file;
  VideoRecorder film(*s.model, g.work() / "frame.mp4", video);
  g.run(s, {&film});
  film.close();
  g.add_frame(file, std::move(caption));
}

void frames(Gallery& g) {
  std::vector<fs::path> presets;
  for (const fs::directory_entry& e : fs::directory_iterator(asset_path("cameras"))) {
    if (e.path().extension() == ".yaml") presets.push_back(e.path());
  }
  std::sort(presets.begin(), presets.end());
  for (const fs::path& preset : presets) {
    if (g.stopped()) return;
    frame(g, "swarm/swap_corners.yaml", kSwarmFrame_s, preset, "frame_" + preset.stem().string() + ".png",
          "`cameras/" + preset.filename().string() + "` on swarm/swap_corners at t = 7 s.");
  }
  frame(g, "paper/s2_x_pd.yaml", kHighFrame_s, asset_path("cameras/chase_720p.yaml"), "frame_chase_5m.png",
        "The chase camera on S2 at 5 m, a second into its 5 m step: the ground below is out of the picture, the dark "
        "drop line shows the height; the set point is the ring ahead, with its pole and its reticle on the ground.");
}

void write_markdown(const Gallery& g, const fs::path& file) {
  std::ofstream md(file);
  md << "# Gallery\n\n"
     << "Every kind of figure quadsim draws and a frame of every camera preset, made from short runs of the "
        "shipped scenarios by one command, so that a change to their style shows in review:\n\n"
     << "```\nbuild/apps/quadsim gallery docs\n```\n\n"
     << "The style (docs/render.md has the video's): one gnuplot preamble for every figure, the legend outside "
        "the data, references black and dashed on top of the responses, the time axis spanning the data, "
        "stacked panels with aligned edges, contacts and a run's early end as labelled red lines. Each figure's "
        "gnuplot script is written beside its PNG by the command that makes it.\n\n## Figures\n\n";
  for (const Item& i : g.figures()) md << "### " << i.file << "\n\n![" << i.file << "](gallery/" << i.file << ")\n\n" << i.caption << "\n\n";
  md << "## Video frames\n\n";
  for (const Item& i : g.frames()) md << "### " << i.file << "\n\n![" << i.file << "](gallery/" << i.file << ")\n\n" << i.caption << "\n\n";
  if (!md) throw OutputError("cannot write " + file.string());
}

}  // namespace

int write_gallery(const fs::path& dir, const StopFlag* stop_flag, std::ostream& log) {
  Gallery g(dir, stop_flag, log);
  for (void (*make)(Gallery&) : {flight_figures, paper_figure, estimate_figure, power_figure, sweep_figures,
                                 compare_figure, fit_figure, surface_figure}) {
    if (g.stopped()) break;
    make(g);
  }
  if (!g.stopped()) frames(g);
  if (g.stopped()) {
    log << "gallery: interrupted; " << (dir / "gallery.md").string() << " left as it was\n";
    return code(stopped_by(stop_flag->load()));
  }
  write_markdown(g, dir / "gallery.md");
  log << "gallery: " << (dir / "gallery.md").string() << '\n';
  return code(ExitCode::ok);
}

}  // namespace quadsim
