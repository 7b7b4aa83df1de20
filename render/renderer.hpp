#pragma once
// Draws a SceneSnapshot through a camera into an off-screen framebuffer and reads back
// RGB and metric range. Owns its OSMesa context: one Renderer per thread, and each call
// makes its context current, so several renderers may share a thread.

#include <Eigen/Core>
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "quadsim/render/camera.hpp"
#include "quadsim/render/gl_context.hpp"
#include "quadsim/render/gl_objects.hpp"
#include "quadsim/render/hud.hpp"
#include "quadsim/render/image.hpp"
#include "quadsim/render/scene.hpp"

namespace quadsim {

// Display colours (0..1) of the surroundings; docs/render.md lists them.
struct Palette {
  Eigen::Vector3f sky_zenith{0.30f, 0.50f, 0.82f};
  Eigen::Vector3f sky_horizon{0.78f, 0.85f, 0.93f};
  Eigen::Vector3f trail{1.0f, 0.55f, 0.10f};
  Eigen::Vector3f marker{0.90f, 0.20f, 0.85f};
  Eigen::Vector3f contact_flash{1.0f, 0.12f, 0.08f};
  float contact_flash_alpha = 0.35f;
  float trail_width_m = 0.025f;
  float marker_radius_m = 0.06f;
  float fog_distance_m = 150.0f;  // range at which fog reaches 63 % [m]
};

class Renderer {
 public:
  // Creates the context and uploads the scene. Throws RenderError (OSMesa, GL, font) or
  // MeshError (an obstacle mesh file).
  explicit Renderer(const SceneDescription& scene, Palette palette = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws one frame at the intrinsics' resolution (width and height >= 1).
  void draw(const SceneSnapshot& snapshot, const CameraIntrinsics& intrinsics, const CameraPose& pose);
  // Waits until the last draw has finished (for timing the raw draw rate).
  void finish();

  // Read back the last draw. The overloads taking an image reuse its storage.
  void read_rgb(RgbImage& image);
  RgbImage read_rgb();
  void read_depth(DepthImage& image);
  DepthImage read_depth();

 private:
  struct VehiclePart {
    GpuMesh mesh;
    int rotor = -1;  // 0..3 for rotor_1..rotor_4
  };
  struct PlacedMesh {
    GpuMesh mesh;
    Eigen::Matrix4f model = Eigen::Matrix4f::Identity();  // object to world
  };
  struct VehicleDraw {
    const GpuMesh* mesh;
    Eigen::Matrix4f model;  // object to world
    Eigen::Vector3f rgb;
    float alpha;
  };
  struct Targets;

  void upload_scene(const SceneDescription& scene);
  void ensure_targets(int width_px, int height_px);
  Eigen::Matrix4f light_view_proj(const Eigen::Vector3d& centre_W) const;
  // Every vehicle part and propeller blade with its pose for this snapshot (none if hidden).
  std::vector<VehicleDraw> vehicle_draws(const SceneSnapshot& snapshot) const;
  void draw_shadow_casters(const std::vector<VehicleDraw>& vehicle, const Eigen::Matrix4f& light_vp);
  void draw_surfaces(const SceneSnapshot& snapshot, const std::vector<VehicleDraw>& vehicle, const CameraPose& pose);
  void draw_sky(const Eigen::Matrix4f& view_proj);
  void draw_translucent(const std::vector<VehicleDraw>& vehicle);
  void draw_trail(const std::vector<Eigen::Vector3d>& trail_W, const Eigen::Vector3d& camera_W);
  void draw_overlay(const SceneSnapshot& snapshot);
  void draw_overlay_triangles(const std::vector<float>& xyuv, const Eigen::Vector4f& rgba, bool textured);
  void set_surface(const Eigen::Matrix4f& model, const Eigen::Vector3f& rgb, float alpha, int mode);

  OsMesaContext context_;  // first member: destroyed last, after every GL object
  Palette palette_;
  Eigen::Vector3d to_light_W_;
  double shadow_extent_m_;
  float checker_m_;
  GlProgram surface_, shadow_, sky_, overlay_;
  std::vector<VehiclePart> vehicle_;
  std::array<Eigen::Vector3f, 4> rotor_hub_B_{};  // blade centres; spin axes pass through them along z_B [m]
  std::array<float, 4> blade_span_m_{};           // tip to tip [m]
  std::array<Eigen::Vector3f, 4> blade_rgb_{};
  std::array<bool, 4> has_rotor_{};
  GpuMesh blade_;
  std::vector<PlacedMesh> obstacles_;
  GpuMesh ground_, marker_;
  GlVertexArray trail_vao_, overlay_vao_, empty_vao_;
  GlBuffer trail_vbo_, overlay_vbo_;
  std::unique_ptr<Targets> targets_;
  std::optional<GlyphAtlas> hud_font_;
  std::vector<float> scratch_;
};

}  // namespace quadsim
