#include "render/camera_preset.hpp"

#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <string>

#include "render/render_error.hpp"

namespace quadsim {
namespace {

using Setter = std::function<void(const YAML::Node&)>;

Eigen::Vector3d vector3(const YAML::Node& node) {
  if (!node.IsSequence() || node.size() != 3) throw YAML::Exception(node.Mark(), "expected [x, y, z]");
  return {node[0].as<double>(), node[1].as<double>(), node[2].as<double>()};
}

Setter number(double& field) {
  return [&field](const YAML::Node& node) { field = node.as<double>(); };
}
Setter integer(int& field) {
  return [&field](const YAML::Node& node) { field = node.as<int>(); };
}
Setter point(Eigen::Vector3d& field) {
  return [&field](const YAML::Node& node) { field = vector3(node); };
}
Setter optional_point(std::optional<Eigen::Vector3d>& field) {
  return [&field](const YAML::Node& node) { field = vector3(node); };
}

// The keys a rig accepts, bound to its fields.
std::map<std::string, Setter> rig_keys(CameraRig& rig) {
  struct Visitor {
    std::map<std::string, Setter> operator()(ChaseRig& r) const {
      return {{"distance_m", number(r.distance_m)},
              {"height_m", number(r.height_m)},
              {"time_constant_s", number(r.time_constant_s)}};
    }
    std::map<std::string, Setter> operator()(LookAtRig& r) const {
      return {{"eye_W", point(r.eye_W)}, {"target_W", optional_point(r.target_W)}};
    }
    std::map<std::string, Setter> operator()(OrbitRig& r) const {
      return {{"centre_W", optional_point(r.centre_W)},
              {"radius_m", number(r.radius_m)},
              {"height_m", number(r.height_m)},
              {"rate_rad_s", number(r.rate_rad_s)},
              {"phase_rad", number(r.phase_rad)}};
    }
    std::map<std::string, Setter> operator()(TopDownRig& r) const { return {{"height_m", number(r.height_m)}}; }
    std::map<std::string, Setter> operator()(OnboardRig& r) const {
      return {{"p_BC", point(r.p_BC)}, {"pitch_down_deg", number(r.pitch_down_deg)}};
    }
  };
  return std::visit(Visitor{}, rig);
}

CameraRig rig_named(const std::string& name) {
  if (name == "chase") return ChaseRig{};
  if (name == "look_at") return LookAtRig{};
  if (name == "orbit") return OrbitRig{};
  if (name == "top_down") return TopDownRig{};
  if (name == "onboard") return OnboardRig{};
  throw YAML::Exception(YAML::Mark::null_mark(),
                        "unknown rig '" + name + "' (chase, look_at, orbit, top_down, onboard)");
}

}  // namespace

CameraSpec load_camera_preset(const std::filesystem::path& file) {
  try {
    const YAML::Node root = YAML::LoadFile(file.string());
    CameraSpec spec;
    spec.rig = rig_named(root["rig"] ? root["rig"].as<std::string>() : "chase");
    std::map<std::string, Setter> keys = rig_keys(spec.rig);
    keys.emplace("rig", [](const YAML::Node&) {});
    keys.emplace("width_px", integer(spec.intrinsics.width_px));
    keys.emplace("height_px", integer(spec.intrinsics.height_px));
    keys.emplace("fov_y_deg", number(spec.intrinsics.fov_y_deg));
    keys.emplace("near_m", number(spec.intrinsics.near_m));
    keys.emplace("far_m", number(spec.intrinsics.far_m));
    for (const auto& entry : root) {
      const std::string key = entry.first.as<std::string>();
      const auto setter = keys.find(key);
      if (setter == keys.end()) throw YAML::Exception(entry.first.Mark(), "unknown key '" + key + "'");
      setter->second(entry.second);
    }
    return spec;
  } catch (const YAML::Exception& error) {
    throw RenderError("camera preset " + file.string() + ": " + error.what());
  }
}

}  // namespace quadsim
