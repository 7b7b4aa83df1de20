#include "quadsim/scenario/video/video_recorder.hpp"

#include <cstdio>

#include "quadsim/render/png_writer.hpp"
#include "quadsim/render/render_error.hpp"
#include "quadsim/render/rotor_spin.hpp"

namespace quadsim {

SceneDescription scene_from_model(const SimModel& model) {
  SceneDescription scene;
  for (const VehicleConstants& v : model.vehicles) scene.vehicles.push_back(v.mesh);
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
      writer_(mp4_file, video_settings(options_.camera, options_.fps)),
      rotor_angle_rad_(model.vehicles.size(), Eigen::Vector4d::Zero()),
      trail_W_(model.vehicles.size()) {
  if (options_.follow < 0 || options_.follow >= model.vehicle_count()) {
    throw RenderError("VideoRecorder: no vehicle " + std::to_string(options_.follow) + " to follow");
  }
}

namespace {

// A HUD line for each active fault: "rotor 3 stopped at 6.20 s" (the vehicle's name first
// with several vehicles).
std::vector<std::string> fault_lines(const SimModel& model, const SimData& data) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < model.config.faults.size(); ++i) {
    const FaultState& state = data.faults[i];
    if (!state.active()) continue;
    const Fault& f = model.config.faults[i];
    char at[32];
    std::snprintf(at, sizeof at, " at %.2f s", *state.began_s);
    const std::string who =
        model.vehicle_count() > 1 ? model.config.vehicles[static_cast<std::size_t>(f.vehicle)].name + ": " : "";
    out.push_back(who + fault_label(f.kind) + at);
  }
  return out;
}

}  // namespace

SceneSnapshot world_snapshot(const SimModel& model, const SimData& data, int focus) {
  SceneSnapshot s;
  s.t_s = data.t_s;
  s.vehicles.resize(data.state.size());
  s.focus = focus;
  for (std::size_t v = 0; v < data.state.size(); ++v) {
    VehicleSnapshot& vehicle = s.vehicles[v];
    vehicle.p_W = data.state[v].p_W;
    vehicle.q_WB = data.state[v].q_WB;
    if (has_wind(model)) vehicle.wind_W_m_s = data.wind_W_m_s[v];
  }
  s.markers_W.push_back(data.reference[static_cast<std::size_t>(focus)].p_W);
  return s;
}

SceneSnapshot camera_snapshot(const SimModel& model, const SimData& data, int focus, const CameraSpec& camera) {
  SceneSnapshot s = world_snapshot(model, data, focus);
  if (std::holds_alternative<OnboardRig>(camera.rig)) {
    s.focused().visible = false;
    s.markers_W.clear();
  }
  s.hud.enabled = camera.hud;
  return s;
}

SceneSnapshot VideoRecorder::snapshot(const SimModel& model, const SimData& data) {
  const double frame_dt_s = 1.0 / clock_.fps();
  SceneSnapshot s = camera_snapshot(model, data, options_.follow, options_.camera);
  for (std::size_t v = 0; v < data.state.size(); ++v) {
    rotor_angle_rad_[v] = advance_rotor_angles(rotor_angle_rad_[v], data.w_rad_s[v], frame_dt_s);
    std::deque<Eigen::Vector3d>& trail_W = trail_W_[v];
    trail_W.push_back(data.state[v].p_W);
    while (static_cast<double>(trail_W.size()) > options_.trail_s * clock_.fps()) trail_W.pop_front();
    s.vehicles[v].rotor_angle_rad = rotor_angle_rad_[v];
    s.vehicles[v].trail_W.assign(trail_W.begin(), trail_W.end());
  }
  s.contact_flash = flash_;
  flash_ = false;
  s.hud.scenario = options_.scenario_name;
  s.hud.controller = options_.controller_name;
  s.hud.extra_lines = fault_lines(model, data);
  return s;
}

std::int64_t VideoRecorder::observe(const SimModel& model, const SimData& data) {
  if (data.t_s >= options_.end_s) return kNeverTick;
  for (int due = clock_.take_due(data.t_s); due > 0; --due) {
    const SceneSnapshot s = snapshot(model, data);
    const VehicleSnapshot& followed = s.focused();
    renderer_.draw(s, options_.camera.intrinsics, director_.next(followed.p_W, followed.q_WB, s.t_s));
    RgbImage frame = renderer_.read_rgb();
    if (!options_.poster_png.empty()) last_frame_ = frame;
    writer_.write(std::move(frame));  // moved into the encoder's queue, not copied
  }
  return clock_.first_tick_due(data.tick + 1, model.dt_s);
}

void VideoRecorder::observe_contacts(const SimModel&, const SimData& data) {
  for (const ContactEvent& e : data.contacts) flash_ = flash_ || e.phase == ContactPhase::begin;
}

void VideoRecorder::close() {
  writer_.close();
  if (!options_.poster_png.empty() && frames() > 0) write_png(options_.poster_png, last_frame_);
}

PlannedOutput planned_video(const std::filesystem::path& mp4_file, const VideoOptions& options) {
  const CameraIntrinsics& in = options.camera.intrinsics;
  const std::int64_t frames = frame_count(options.end_s, options.fps);
  const double bytes =
      static_cast<double>(frames) * (kVideoFrameBytes + in.width_px * in.height_px * kVideoBytesPerPixel);
  return {mp4_file, bytes >= 1.8e19 ? UINTMAX_MAX : static_cast<std::uintmax_t>(bytes),
          std::to_string(frames) + " frames of " + std::to_string(in.width_px) + "x" + std::to_string(in.height_px)};
}

}  // namespace quadsim
