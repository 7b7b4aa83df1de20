#pragma once
// Camera presets: small YAML files in assets/cameras/ with the intrinsics and one rig.
// Every key is optional and defaults to the struct defaults in camera.hpp; unknown keys
// are errors, so a typo does not silently fall back to a default.
//
//   rig: chase            # chase | look_at | orbit | top_down | onboard
//   width_px: 1280
//   height_px: 720
//   fov_y_deg: 60
//   distance_m: 2.2       # rig keys: the field names of the rig struct
//   eye_W: [-4, -4, 2.5]  # vectors as 3-element sequences

#include <filesystem>

#include "render/camera.hpp"

namespace quadsim {

// Throws RenderError naming the file and the offending key.
CameraSpec load_camera_preset(const std::filesystem::path& file);

}  // namespace quadsim
