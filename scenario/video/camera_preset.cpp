// Camera presets (assets/cameras/*.yaml, docs/render.md), read through the schema reader:
// the intrinsics and one rig, every key optional with the defaults of render/camera.hpp.
//
//   rig: chase            # chase | look_at | orbit | top_down | onboard
//   width_px: 1280
//   fov_y_deg: 60
//   distance_m: 2.2       # rig keys: the field names of the rig struct
//   eye_W: [-4, -4, 2.5]  # vectors as 3-element lists
//   hud: false            # no HUD (a sensor's image); default true

#include "quadsim/scenario/video/camera_preset.hpp"
#include "quadsim/scenario/video/detail/camera_reader.hpp"

namespace quadsim::schema {

namespace {

const Keys kRigs{"chase", "look_at", "orbit", "top_down", "onboard"};

Keys camera_keys(std::string_view rig) {
  Keys keys{"rig", "width_px", "height_px", "fov_y_deg", "near_m", "far_m", "hud"};
  const auto add = [&](std::initializer_list<std::string_view> more) { keys.insert(keys.end(), more); };
  if (rig == "chase") add({"distance_m", "height_m", "time_constant_s"});
  if (rig == "look_at") add({"eye_W", "target_W"});
  if (rig == "orbit") add({"centre_W", "radius_m", "height_m", "rate_rad_s", "phase_rad"});
  if (rig == "top_down") add({"height_m"});
  if (rig == "onboard") add({"p_BC", "pitch_down_deg"});
  return keys;
}

std::optional<Eigen::Vector3d> optional_point(const Map& m, std::string_view key) {
  if (!m.has(key)) return std::nullopt;
  return m.vector3(key, Eigen::Vector3d::Zero());
}

CameraRig read_rig(const Map& m, std::string_view rig) {
  if (rig == "look_at") {
    LookAtRig r;
    return LookAtRig{m.vector3("eye_W", r.eye_W), optional_point(m, "target_W")};
  }
  if (rig == "orbit") {
    OrbitRig r;
    r.centre_W = optional_point(m, "centre_W");
    r.radius_m = m.number("radius_m", r.radius_m, kPositive);
    r.height_m = m.number("height_m", r.height_m);
    r.rate_rad_s = m.number("rate_rad_s", r.rate_rad_s);
    r.phase_rad = m.number("phase_rad", r.phase_rad);
    return r;
  }
  if (rig == "top_down") return TopDownRig{m.number("height_m", TopDownRig{}.height_m, kPositive)};
  if (rig == "onboard") {
    OnboardRig r;
    return OnboardRig{m.vector3("p_BC", r.p_BC), m.number("pitch_down_deg", r.pitch_down_deg, Range{-90.0, 90.0})};
  }
  ChaseRig r;
  r.distance_m = m.number("distance_m", r.distance_m, kNonNegative);
  r.height_m = m.number("height_m", r.height_m);
  r.time_constant_s = m.number("time_constant_s", r.time_constant_s, kNonNegative);
  return r;
}

int pixels(const Map& m, std::string_view key, int fallback) {
  return m.has(key) ? static_cast<int>(m.at(key).integer(Range{1.0, 16384.0})) : fallback;
}

}  // namespace

CameraSpec read_camera(const Value& value) {
  const Value rig_value = value.child("rig");
  const std::string rig = rig_value.present() ? rig_value.choice(kRigs) : "chase";
  const Map m(value, camera_keys(rig));
  CameraSpec spec;
  CameraIntrinsics& in = spec.intrinsics;
  in.width_px = pixels(m, "width_px", in.width_px);
  in.height_px = pixels(m, "height_px", in.height_px);
  in.fov_y_deg = m.number("fov_y_deg", in.fov_y_deg, Range{0.0, 180.0, true});
  in.near_m = m.number("near_m", in.near_m, kPositive);
  in.far_m = m.number("far_m", in.far_m, Range{in.near_m, kInf, true});
  spec.rig = read_rig(m, rig);
  spec.hud = !m.has("hud") || m.at("hud").boolean();
  return spec;
}

}  // namespace quadsim::schema

namespace quadsim {

CameraSpec load_camera_preset(const std::filesystem::path& file) {
  return schema::read_file(file, "camera preset", schema::read_camera);
}

}  // namespace quadsim
