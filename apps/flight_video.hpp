#pragma once
// The flight video of a run: samples the simulation at the video rate from sim time
// (never from the physics step), adapts the engine's state into the renderer's snapshot,
// and streams the frames into an MP4. It reads the world; it never steps it.

#include <deque>
#include <filesystem>
#include <memory>
#include <string>

#include "engine/sim.hpp"
#include "render/camera.hpp"
#include "render/frame_clock.hpp"
#include "render/mp4_writer.hpp"
#include "render/renderer.hpp"

namespace quadsim {

struct FlightVideoOptions {
  std::filesystem::path camera_preset = asset_path("cameras/chase_720p.yaml");
  int fps = 30;                 // video frames per second of sim time
  std::string scenario_name;    // for the HUD
  std::string controller_name;  // for the HUD
  double trail_s = 8.0;         // how much past path the trail shows [s]
};

// The scene the renderer builds from the world's description: the vehicle mesh and
// every obstacle, primitives in a neutral stone colour.
SceneDescription scene_from_model(const SimModel& model);

class FlightVideo {
 public:
  // Opens the renderer and the MP4 (temporary name until close()). Throws RenderError,
  // MeshError or std::runtime_error naming the camera preset.
  FlightVideo(const SimModel& model, const std::filesystem::path& mp4_file, const FlightVideoOptions& options);

  // Renders every frame due at data.t_s (call with the state before each physics step
  // and once after the last). Contact begins since the previous frame flash.
  void observe(const SimData& data);

  // Finalizes a playable MP4 of what was rendered; also done by the destructor, so an
  // interrupted or diverged run still leaves its video.
  void close();

  std::int64_t frames() const { return clock_.frames_taken(); }

 private:
  SceneSnapshot snapshot(const SimData& data);

  CameraSpec camera_;
  CameraDirector director_;
  FrameClock clock_;
  Renderer renderer_;
  Mp4Writer writer_;
  FlightVideoOptions options_;
  Eigen::Vector4d rotor_angle_rad_ = Eigen::Vector4d::Zero();
  std::deque<Eigen::Vector3d> trail_W_;
  std::size_t contacts_seen_ = 0;  // contact_history entries already flashed
};

}  // namespace quadsim
