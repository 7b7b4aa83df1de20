#pragma once
// HUD text with FreeType: an ASCII glyph atlas rasterised once, laid out as textured
// quads in pixel coordinates.

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "quadsim/render/detail/gl_objects.hpp"
#include "quadsim/render/scene.hpp"

namespace quadsim {

inline const std::filesystem::path kHudFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf";

// The HUD lines for a snapshot: time, scenario and controller, position, attitude (ZYX
// Euler angles in degrees), then the caller's extra lines.
std::vector<std::string> hud_lines(const SceneSnapshot& snapshot);

// What the HUD keeps clear of: the followed vehicle (if on screen) and the others [px].
struct HudAvoid {
  std::vector<Eigen::Vector2d> followed_px, others_px;
};

// The top-left corner of the HUD box (box_px, inside a viewport_px image, margin_px from
// its edges) [px from the top left]: of the four corners, top left, top right, bottom
// left, bottom right, the first whose box, grown by 5 % of the image height, covers the
// followed vehicle never if another does not, and the fewest others.
Eigen::Vector2f hud_corner_px(const HudAvoid& avoid, const Eigen::Vector2f& box_px, const Eigen::Vector2f& viewport_px,
                              float margin_px);

class GlyphAtlas {
 public:
  // Throws RenderError naming the font file if FreeType cannot load it.
  GlyphAtlas(const std::filesystem::path& font_file, int pixel_size);

  // Two triangles per visible glyph, as (x, y, u, v) floats; x, y in pixels from the top
  // left, `top_px` is the top of the first line.
  void layout(const std::vector<std::string>& lines, float left_px, float top_px, std::vector<float>& xyuv) const;
  float line_height_px() const { return line_height_px_; }
  float text_width_px(const std::string& line) const;
  GLuint texture() const { return texture_.id(); }
  int pixel_size() const { return pixel_size_; }

 private:
  struct Glyph {
    float u0 = 0, v0 = 0, u1 = 0, v1 = 0;  // atlas rectangle [0..1]
    float width_px = 0, height_px = 0;
    float bearing_x_px = 0, bearing_y_px = 0;
    float advance_px = 0;
  };
  static constexpr int kFirst = 32, kLast = 126;
  std::array<Glyph, kLast - kFirst + 1> glyphs_{};
  float line_height_px_ = 0;
  float ascender_px_ = 0;
  int pixel_size_;
  GlTexture texture_;
};

}  // namespace quadsim
