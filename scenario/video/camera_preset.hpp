#pragma once
// A camera preset (assets/cameras/*.yaml, docs/render.md): the intrinsics and one rig,
// read through the schema reader, every error a ScenarioError at file:line:column.

#include <filesystem>

#include "quadsim/render/camera.hpp"

namespace quadsim {

CameraSpec load_camera_preset(const std::filesystem::path& file);

}  // namespace quadsim
