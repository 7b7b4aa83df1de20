// Rendering throughput, one run printing every figure (see docs/render.md):
//   1. 1280x720 chase-camera video of a 10 s synthetic circle flight at 30 fps:
//      raw draw rate vs end-to-end (draw, readback, RGB->YUV, H.264), real-time factor, file size;
//   2. 64x48 RGB + range camera frames per second.
// Usage: bench_render [--out FILE.mp4]   (default /tmp/quadsim_bench_render.mp4)
// Wall-clock timing lives here only; nothing in render/ reads a clock.

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "quadsim/render/camera.hpp"
#include "quadsim/render/frame_clock.hpp"
#include "quadsim/render/mp4_writer.hpp"
#include "quadsim/render/renderer.hpp"
#include "quadsim/render/rotor_spin.hpp"
#include "quadsim/scenario/config/config_files.hpp"
#include "quadsim/scenario/video/camera_preset.hpp"

namespace quadsim {
namespace {

constexpr double kDuration_s = 10.0;
constexpr int kFps = 30;
constexpr double kPhysicsDt_s = 1e-3;
constexpr double kCircleRadius_m = 3.0;
constexpr double kAltitude_m = 1.5;
constexpr double kHoverSpeed_rad_s = 620.6;
constexpr int kTrailPoints = 150;
constexpr int kSensorFrames = 3000;

// Vehicle on a horizontal circle, one lap per run, nose along the velocity and banked
// into the turn (centripetal acceleration from thrust tilt).
SceneSnapshot circle_flight(double t_s) {
  const double omega_rad_s = 2.0 * std::numbers::pi / kDuration_s;
  const double angle = omega_rad_s * t_s;
  SceneSnapshot snapshot;
  snapshot.t_s = t_s;
  snapshot.focused().p_W = {kCircleRadius_m * std::cos(angle), kCircleRadius_m * std::sin(angle), kAltitude_m};
  const double bank_rad = std::atan(omega_rad_s * omega_rad_s * kCircleRadius_m / 9.81);
  snapshot.focused().q_WB = Eigen::AngleAxisd(angle + std::numbers::pi / 2, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(-bank_rad, Eigen::Vector3d::UnitX());
  snapshot.hud.scenario = "bench_circle";
  snapshot.hud.controller = "synthetic";
  return snapshot;
}

SceneDescription bench_scene() {
  SceneDescription scene = default_scene();
  scene.obstacles.push_back(scene_obstacle("block", BoxShape{{0.5, 0.5, 1.0}}, {0.0, 0.0, 1.0}, {0.6f, 0.55f, 0.5f}));
  scene.obstacles.push_back(scene_obstacle("post", CylinderShape{0.3, 1.5}, {5.0, 2.0, 1.5}, {0.3f, 0.4f, 0.7f}));
  scene.obstacles.push_back(scene_obstacle("pillar", MeshShape{"meshes/pillar.glb"}, {-5.0, -1.0, 0.0}));
  return scene;
}

// Walks the flight at physics rate and calls frame(snapshot) at video rate: 300 frames.
int for_each_video_frame(const std::function<void(const SceneSnapshot&)>& frame) {
  FrameClock clock(kFps);
  std::vector<Eigen::Vector3d> trail_W;
  Eigen::Vector4d rotor_angle_rad = Eigen::Vector4d::Zero();
  const auto steps = static_cast<int>(std::llround(kDuration_s / kPhysicsDt_s));
  for (int i = 0; i < steps; ++i) {
    const double t_s = i * kPhysicsDt_s;
    for (int due = clock.take_due(t_s); due > 0; --due) {
      SceneSnapshot snapshot = circle_flight(t_s);
      trail_W.push_back(snapshot.focused().p_W);
      if (trail_W.size() > kTrailPoints) trail_W.erase(trail_W.begin());
      rotor_angle_rad = advance_rotor_angles(rotor_angle_rad, Eigen::Vector4d::Constant(kHoverSpeed_rad_s), 1.0 / kFps);
      snapshot.focused().trail_W = trail_W;
      snapshot.focused().rotor_angle_rad = rotor_angle_rad;
      snapshot.markers_W = {{kCircleRadius_m, 0.0, kAltitude_m}, {-kCircleRadius_m, 0.0, kAltitude_m}};
      frame(snapshot);
    }
  }
  return static_cast<int>(clock.frames_taken());
}

// Wall time, and CPU time of the whole process (llvmpipe and x264 threads included): on a
// machine shared with other jobs the CPU figure shows the cost, the wall figure the rate.
struct Timing {
  double wall_s = 0.0;
  double cpu_s = 0.0;
};

template <class Work>
Timing measure(Work&& work) {
  const auto wall_start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  work();
  return {std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(),
          static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC};
}

void print_rate(const char* label, int frames, const Timing& timing) {
  std::printf("  %-50s %8.1f fps   (%6.2f ms CPU per frame)\n", label, frames / timing.wall_s,
              1e3 * timing.cpu_s / frames);
}

void run_benchmarks(const std::string& video_file) {
  Renderer renderer(bench_scene());
  const CameraSpec chase = load_camera_preset(asset_path("cameras/chase_720p.yaml"));

  // Warm-up: shader compilation and target allocation happen on the first draw.
  renderer.draw(circle_flight(0.0), chase.intrinsics, look_at({-3, 0, 2}, {0, 0, 1}));
  renderer.finish();

  int raw_frames = 0;
  CameraDirector raw_director(chase);
  const Timing raw = measure([&] {
    raw_frames = for_each_video_frame([&](const SceneSnapshot& s) {
      renderer.draw(s, chase.intrinsics, raw_director.next(s.focused().p_W, s.focused().q_WB, s.t_s));
      renderer.finish();
    });
  });

  int readback_frames = 0;
  CameraDirector readback_director(chase);
  RgbImage frame;
  const Timing readback = measure([&] {
    readback_frames = for_each_video_frame([&](const SceneSnapshot& s) {
      renderer.draw(s, chase.intrinsics, readback_director.next(s.focused().p_W, s.focused().q_WB, s.t_s));
      renderer.read_rgb(frame);
    });
  });

  // End-to-end for the fastest x264 preset, for veryfast at CRF 20 (the former default,
  // of the same quality as the default), and for the default last, so that its video is
  // the one kept.
  VideoSettings settings;
  settings.width_px = chase.intrinsics.width_px;
  settings.height_px = chase.intrinsics.height_px;
  settings.fps = kFps;
  struct EndToEnd {
    VideoSettings video;
    int frames = 0;
    Timing timing;
    std::uintmax_t file_bytes = 0;
  };
  std::vector<EndToEnd> end_to_end;
  VideoSettings ultrafast = settings, veryfast = settings;
  ultrafast.preset = "ultrafast";
  veryfast.preset = "veryfast";
  veryfast.crf = 20;
  for (const VideoSettings& video : {ultrafast, veryfast, settings}) {
    EndToEnd run{video, 0, {}, 0};
    CameraDirector director(chase);
    run.timing = measure([&] {
      Mp4Writer writer(video_file, video);
      run.frames = for_each_video_frame([&](const SceneSnapshot& s) {
        renderer.draw(s, chase.intrinsics, director.next(s.focused().p_W, s.focused().q_WB, s.t_s));
        writer.write(renderer.read_rgb());
      });
      writer.close();
    });
    run.file_bytes = std::filesystem::file_size(video_file);
    end_to_end.push_back(run);
  }

  const CameraSpec sensor = load_camera_preset(asset_path("cameras/sensor_64x48.yaml"));
  CameraDirector sensor_director(sensor);
  RgbImage rgb;
  DepthImage range;
  const Timing camera = measure([&] {
    for (int i = 0; i < kSensorFrames; ++i) {
      SceneSnapshot s = circle_flight(i * kDuration_s / kSensorFrames);
      s.hud.enabled = false;
      s.focused().visible = false;
      renderer.draw(s, sensor.intrinsics, sensor_director.next(s.focused().p_W, s.focused().q_WB, s.t_s));
      renderer.read_rgb(rgb);
      renderer.read_depth(range);
    }
  });

  std::printf("bench_render: %d x %d chase camera, %.0f s flight at %d fps (%d frames)\n", settings.width_px,
              settings.height_px, kDuration_s, kFps, raw_frames);
  print_rate("raw draw", raw_frames, raw);
  print_rate("draw + RGB readback", readback_frames, readback);
  for (const EndToEnd& run : end_to_end) {
    const std::string x264 = run.video.preset + " crf " + std::to_string(run.video.crf);
    print_rate(("end-to-end (+ yuv420p, x264 " + x264 + ")").c_str(), run.frames, run.timing);
    std::printf("    %.2f MB, x264 threads %d\n", run.file_bytes / 1e6, run.video.encoder_threads);
    std::printf("    end-to-end / raw draw %.2f (target >= 0.75), real-time factor 720p30 %.2f x (target >= 2)\n",
                (run.frames / run.timing.wall_s) / (raw_frames / raw.wall_s), kDuration_s / run.timing.wall_s);
  }
  std::printf("  video (x264 %s) written to %s\n", settings.preset.c_str(), video_file.c_str());
  std::printf("bench_render: %d x %d RGB + range camera\n", sensor.intrinsics.width_px, sensor.intrinsics.height_px);
  print_rate("draw + RGB + range readback", kSensorFrames, camera);
  std::printf("  (target >= 3000 fps)\n");
}

}  // namespace
}  // namespace quadsim

int main(int argc, char** argv) {
  CLI::App app{"bench_render: video and camera-frame throughput of render/"};
  std::string video_file = "/tmp/quadsim_bench_render.mp4";
  app.add_option("--out", video_file, "Where the benchmark video goes")->type_name("FILE.mp4");
  CLI11_PARSE(app, argc, argv);
  quadsim::run_benchmarks(video_file);
  return 0;
}
