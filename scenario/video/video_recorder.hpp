#pragma once
// The flight video of a run, as an observer: it asks to see the world at the ticks where
// video frames fall due (from sim time, never from the physics step), adapts the engine's
// state into the renderer's snapshot, and streams the frames into an MP4. It reads the
// world; it never steps it, so a run goes many ticks between two frames.

#include <deque>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "quadsim/engine/observer.hpp"
#include "quadsim/engine/sim.hpp"
#include "quadsim/render/camera.hpp"
#include "quadsim/render/frame_clock.hpp"
#include "quadsim/render/mp4_writer.hpp"
#include "quadsim/render/renderer.hpp"
#include "quadsim/world/output_file.hpp"

namespace quadsim {

struct VideoOptions {
  CameraSpec camera;            // e.g. load_camera_preset(asset_path("cameras/chase_720p.yaml"))
  int fps = 30;                 // video frames per second of sim time
  std::string scenario_name;    // for the HUD
  std::string controller_name;  // for the HUD
  double trail_s = 8.0;         // how much past path each vehicle's trail shows [s]
  int follow = 0;               // the vehicle the camera follows and the HUD reads out
  // Frames fall at t = k / fps for t < end_s: a run of T seconds has exactly fps T frames.
  double end_s = std::numeric_limits<double>::infinity();
  // If set, close() also writes the last frame rendered to this PNG (a poster frame).
  std::filesystem::path poster_png;
};

// The scene the renderer builds from the world's description: every vehicle's mesh and
// every obstacle, primitives in a neutral stone colour.
SceneDescription scene_from_model(const SimModel& model);

// The world now as the renderer's snapshot: every vehicle's pose (and the air at it, in
// moving air), the set point of `focus` as a marker; no trails, spin or HUD text.
SceneSnapshot world_snapshot(const SimModel& model, const SimData& data, int focus);

// The world as `camera` shows it, following `focus`: from an onboard rig without the
// vehicle's own airframe and set point (it sees the world, not itself); the HUD on as the
// preset says, its text the caller's.
SceneSnapshot camera_snapshot(const SimModel& model, const SimData& data, int focus, const CameraSpec& camera);

// The video's frames (frame_count of end_s at fps), each about kVideoFrameBytes plus
// kVideoBytesPerPixel per pixel, for require_output_space: x264 at the recorder's CRF
// packs S2's 450 frames into 0.0027 (top-down) to 0.0105 (orbit) B per pixel at 720p, and
// 238 B per frame at 64x48; so 256 B + 0.012 B per pixel.
inline constexpr double kVideoFrameBytes = 256.0;
inline constexpr double kVideoBytesPerPixel = 0.012;
PlannedOutput planned_video(const std::filesystem::path& mp4_file, const VideoOptions& options);

class VideoRecorder final : public Observer {
 public:
  // Opens the renderer and the MP4 (temporary name until close()). Throws RenderError,
  // MeshError or OutputError.
  VideoRecorder(const SimModel& model, const std::filesystem::path& mp4_file, VideoOptions options);

  // Renders every frame due at data.t_s and asks for the tick of the next one.
  std::int64_t observe(const SimModel& model, const SimData& data) override;
  // A contact that begins flashes the next frame.
  void observe_contacts(const SimModel& model, const SimData& data) override;

  // Finalizes a playable MP4 of what was rendered, and the poster frame if asked for;
  // the MP4 also by the destructor, so an interrupted or diverged run still leaves its
  // video. Throws RenderError if the poster cannot be written.
  void close();

  std::int64_t frames() const { return clock_.frames_taken(); }

 private:
  SceneSnapshot snapshot(const SimModel& model, const SimData& data);

  VideoOptions options_;
  CameraDirector director_;
  FrameClock clock_;
  Renderer renderer_;
  Mp4Writer writer_;
  // Per vehicle: its propellers' visual angles and its trail.
  std::vector<Eigen::Vector4d> rotor_angle_rad_;
  std::vector<std::deque<Eigen::Vector3d>> trail_W_;
  bool flash_ = false;  // a contact began since the last frame
  RgbImage last_frame_;  // kept only for options_.poster_png
};

}  // namespace quadsim
