#include "quadsim/scenario/video_recorder.hpp"

#include "quadsim/render/rotor_spin.hpp"

namespace quadsim {

SceneDescription scene_from_model(const SimModel& model) {
  SceneDescription scene;
  scene.vehicle = *model.vehicles.front().mesh;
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

VideoRecorder::VideoRecorder(const SimModel& model, const std::filesystem::path& mp4_file, VideoOptions options)
    : options_(std::move(options)),
      director_(options_.camera),
      clock_(options_.fps),
      renderer_(scene_from_model(model)),
      writer_(mp4_file, video_settings(options_.camera, options_.fps)) {}

SceneSnapshot VideoRecorder::snapshot(const SimData& data) {
  const double frame_dt_s = 1.0 / clock_.fps();
  rotor_angle_rad_ = advance_rotor_angles(rotor_angle_rad_, data.w_rad_s.front(), frame_dt_s);
  trail_W_.push_back(data.state.front().p_W);
  while (static_cast<double>(trail_W_.size()) > options_.trail_s * clock_.fps()) trail_W_.pop_front();

  SceneSnapshot s;
  s.t_s = data.t_s;
  s.p_W = data.state.front().p_W;
  s.q_WB = data.state.front().q_WB;
  s.rotor_angle_rad = rotor_angle_rad_;
  s.trail_W.assign(trail_W_.begin(), trail_W_.end());
  s.markers_W.push_back(data.reference.front().p_W);
  s.contact_flash = flash_;
  flash_ = false;
  s.hud.scenario = options_.scenario_name;
  s.hud.controller = options_.controller_name;
  return s;
}

std::int64_t VideoRecorder::observe(const SimModel& model, const SimData& data) {
  if (data.t_s >= options_.end_s) return kNeverTick;
  for (int due = clock_.take_due(data.t_s); due > 0; --due) {
    const SceneSnapshot s = snapshot(data);
    renderer_.draw(s, options_.camera.intrinsics, director_.next(s.p_W, s.q_WB, s.t_s));
    writer_.write(renderer_.read_rgb());  // moved into the encoder's queue, not copied
  }
  return clock_.first_tick_due(data.tick + 1, model.dt_s);
}

void VideoRecorder::observe_contacts(const SimModel&, const SimData& data) {
  for (const ContactEvent& e : data.contacts) flash_ = flash_ || e.phase == ContactPhase::begin;
}

void VideoRecorder::close() { writer_.close(); }

}  // namespace quadsim
