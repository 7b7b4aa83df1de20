#include "apps/flight_video.hpp"

#include "render/camera_preset.hpp"
#include "render/rotor_spin.hpp"

namespace quadsim {

SceneDescription scene_from_model(const SimModel& model) {
  SceneDescription scene;
  // The analytical backend loads no meshes; the video still shows the vehicle.
  const VehicleDesc& v = model.config.vehicle;
  scene.vehicle =
      model.vehicle_mesh.parts.empty() ? load_mesh(v.mesh_file, static_cast<float>(v.mesh_scale)) : model.vehicle_mesh;
  for (const Obstacle& o : model.config.world.obstacles) scene.obstacles.push_back({o});
  return scene;
}

namespace {

VideoSettings video_settings(const CameraSpec& camera, int fps) {
  VideoSettings v;
  v.width_px = camera.intrinsics.width_px;
  v.height_px = camera.intrinsics.height_px;
  v.fps = fps;
  return v;
}

}  // namespace

FlightVideo::FlightVideo(const SimModel& model, const std::filesystem::path& mp4_file,
                         const FlightVideoOptions& options)
    : camera_(load_camera_preset(options.camera_preset)),
      director_(camera_),
      clock_(options.fps),
      renderer_(scene_from_model(model)),
      writer_(mp4_file, video_settings(camera_, options.fps)),
      options_(options) {}

SceneSnapshot FlightVideo::snapshot(const SimData& data) {
  const double frame_dt_s = 1.0 / clock_.fps();
  rotor_angle_rad_ = advance_rotor_angles(rotor_angle_rad_, data.w_rad_s, frame_dt_s);
  trail_W_.push_back(data.state.p_W);
  while (static_cast<double>(trail_W_.size()) > options_.trail_s * clock_.fps()) trail_W_.pop_front();

  SceneSnapshot s;
  s.t_s = data.t_s;
  s.p_W = data.state.p_W;
  s.q_WB = data.state.q_WB;
  s.rotor_angle_rad = rotor_angle_rad_;
  s.trail_W.assign(trail_W_.begin(), trail_W_.end());
  s.markers_W.push_back(data.reference.p_W);
  for (; contacts_seen_ < data.contact_history.size(); ++contacts_seen_) {
    s.contact_flash = s.contact_flash || data.contact_history[contacts_seen_].phase == ContactPhase::begin;
  }
  s.hud.scenario = options_.scenario_name;
  s.hud.controller = options_.controller_name;
  return s;
}

void FlightVideo::observe(const SimData& data) {
  for (int due = clock_.take_due(data.t_s); due > 0; --due) {
    const SceneSnapshot s = snapshot(data);
    renderer_.draw(s, camera_.intrinsics, director_.next(s.p_W, s.q_WB, s.t_s));
    writer_.write(renderer_.read_rgb());  // moved into the encoder's queue, not copied
  }
}

void FlightVideo::close() { writer_.close(); }

}  // namespace quadsim
