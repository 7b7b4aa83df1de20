#pragma once
// In-memory frames: what tests inspect and what a camera sensor would hand a controller.
// Rows are stored top row first (image convention, v grows downwards).

#include <cstdint>
#include <vector>

namespace quadsim {

struct RgbImage {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> rgb;  // 3 bytes per pixel, row-major, top row first

  const std::uint8_t* pixel(int u_px, int v_px) const {
    return &rgb[3 * (static_cast<std::size_t>(v_px) * width_px + u_px)];
  }
};

// Metric range: Euclidean distance from the camera centre to the surface seen through
// the pixel centre, along the pixel's ray [m]. Sky pixels hold +infinity.
struct DepthImage {
  int width_px = 0;
  int height_px = 0;
  std::vector<float> range_m;  // row-major, top row first

  float at(int u_px, int v_px) const { return range_m[static_cast<std::size_t>(v_px) * width_px + u_px]; }
};

}  // namespace quadsim
