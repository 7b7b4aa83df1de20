#pragma once
// Draws a SceneSnapshot through a camera into an off-screen framebuffer and reads back
// RGB and metric range. Owns its OSMesa context: one Renderer per thread, and each call
// makes its context current, so several renderers may share a thread.

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "quadsim/render/camera.hpp"
#include "quadsim/render/image.hpp"
#include "quadsim/render/scene.hpp"

namespace quadsim {

// Display colours (0..1) of the surroundings; docs/render.md lists them.
struct Palette {
  Eigen::Vector3f sky_zenith{0.30f, 0.50f, 0.82f};
  Eigen::Vector3f sky_horizon{0.78f, 0.85f, 0.93f};
  // Trail colours, vehicle i drawn in trails[i % size]: orange, cyan, lime, violet, gold, rose.
  std::vector<Eigen::Vector3f> trails{{1.0f, 0.55f, 0.10f}, {0.10f, 0.80f, 0.95f}, {0.45f, 0.90f, 0.20f},
                                      {0.60f, 0.35f, 0.95f}, {0.95f, 0.85f, 0.15f}, {0.95f, 0.35f, 0.55f}};
  // The set point (SceneSnapshot::markers_W): a ring about it, wider than the followed
  // vehicle, a thin pole down to the ground and a reticle there, so that a vehicle on its
  // set point sits inside the ring instead of looking like a part of it.
  Eigen::Vector3f marker{0.90f, 0.20f, 0.85f};
  float marker_ring_scale = 1.6f;     // ring radius over the followed vehicle's footprint radius [-]
  float marker_line_width_m = 0.02f;  // the ring's width, the crosshair's bars [m]
  // Under every vehicle a dark disc of its footprint on the ground, which stays visible
  // at any height (the sun's shadow falls aside and thins with height), and a dark drop
  // line from it up to the vehicle, which a chase view sees when the ground below is out
  // of its picture.
  float ground_marker_alpha = 0.4f;
  Eigen::Vector3f contact_flash{1.0f, 0.12f, 0.08f};
  float contact_flash_alpha = 0.35f;
  float trail_width_m = 0.025f;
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

  // Draws one frame at the intrinsics' resolution (width and height >= 1). The snapshot
  // has one VehicleSnapshot per vehicle of the scene (else RenderError).
  void draw(const SceneSnapshot& snapshot, const CameraIntrinsics& intrinsics, const CameraPose& pose);
  // Waits until the last draw has finished (for timing the raw draw rate).
  void finish();

  // Read back the last draw. The overloads taking an image reuse its storage.
  void read_rgb(RgbImage& image);
  RgbImage read_rgb();
  void read_depth(DepthImage& image);
  DepthImage read_depth();

  class Impl;  // the OSMesa context and GL objects (renderer.cpp)

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace quadsim
