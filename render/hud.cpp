#include "quadsim/render/detail/hud.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>
#include <cstdio>
#include <cstdint>
#include <memory>
#include <numbers>

#include "quadsim/models/rigid_body.hpp"
#include "quadsim/render/render_error.hpp"

namespace quadsim {
namespace {

template <class... Numbers>
std::string format(const char* pattern, Numbers... numbers) {
  std::array<char, 160> buffer{};
  std::snprintf(buffer.data(), buffer.size(), pattern, numbers...);
  return buffer.data();
}

struct FreeTypeDeleter {
  void operator()(FT_Library library) const { FT_Done_FreeType(library); }
  void operator()(FT_Face face) const { FT_Done_Face(face); }
};

}  // namespace

std::vector<std::string> hud_lines(const SceneSnapshot& snapshot) {
  constexpr double kRadToDeg = 180.0 / std::numbers::pi;
  std::vector<std::string> lines = {format("t %8.3f s", snapshot.t_s) + "   scenario " + snapshot.hud.scenario +
                                    "   controller " + snapshot.hud.controller};
  if (!snapshot.vehicles.empty()) {
    const VehicleSnapshot& vehicle = snapshot.focused();
    const EulerAngles eta = euler_from_rotation(vehicle.q_WB.toRotationMatrix()) * kRadToDeg;
    lines.push_back(format("x %+8.3f  y %+8.3f  z %+8.3f m", vehicle.p_W.x(), vehicle.p_W.y(), vehicle.p_W.z()));
    lines.push_back(format("roll %+7.2f  pitch %+7.2f  yaw %+7.2f deg", eta.x(), eta.y(), eta.z()));
    if (vehicle.wind_W_m_s) {
      const Eigen::Vector3d& w = *vehicle.wind_W_m_s;
      lines.push_back(format("wind %+6.2f %+6.2f %+6.2f m/s  |w| %5.2f m/s", w.x(), w.y(), w.z(), w.norm()));
    }
  }
  lines.insert(lines.end(), snapshot.hud.extra_lines.begin(), snapshot.hud.extra_lines.end());
  return lines;
}

Eigen::Vector2f hud_corner_px(const HudAvoid& avoid, const Eigen::Vector2f& box_px, const Eigen::Vector2f& viewport_px,
                              float margin_px) {
  const float right = viewport_px.x() - margin_px - box_px.x(), bottom = viewport_px.y() - margin_px - box_px.y();
  const std::array<Eigen::Vector2f, 4> corners{Eigen::Vector2f(margin_px, margin_px), Eigen::Vector2f(right, margin_px),
                                               Eigen::Vector2f(margin_px, bottom), Eigen::Vector2f(right, bottom)};
  const double clearance_px = 0.05 * viewport_px.y();
  const auto covered = [&](const Eigen::Vector2f& corner, const std::vector<Eigen::Vector2d>& points_px) {
    std::size_t n = 0;
    for (const Eigen::Vector2d& p : points_px) {
      const Eigen::Vector2d lo = corner.cast<double>().array() - clearance_px;
      const Eigen::Vector2d hi = (corner + box_px).cast<double>().array() + clearance_px;
      n += (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all() ? 1 : 0;
    }
    return n;
  };
  // The followed vehicle outweighs all the others together.
  const std::size_t followed_weight = avoid.others_px.size() + 1;
  std::size_t best = 0, best_score = SIZE_MAX;
  for (std::size_t c = 0; c < corners.size(); ++c) {
    const std::size_t score = followed_weight * covered(corners[c], avoid.followed_px) + covered(corners[c], avoid.others_px);
    if (score < best_score) best = c, best_score = score;
  }
  return corners[best];
}

GlyphAtlas::GlyphAtlas(const std::filesystem::path& font_file, int pixel_size)
    : pixel_size_(pixel_size), texture_(make_texture()) {
  FT_Library raw_library = nullptr;
  if (FT_Init_FreeType(&raw_library) != 0) throw RenderError("FreeType: cannot initialise the library");
  std::unique_ptr<FT_LibraryRec_, FreeTypeDeleter> library(raw_library);
  FT_Face raw_face = nullptr;
  if (FT_New_Face(library.get(), font_file.c_str(), 0, &raw_face) != 0) {
    throw RenderError("FreeType: cannot load the HUD font " + font_file.string() + " (Debian: fonts-dejavu-core)");
  }
  std::unique_ptr<FT_FaceRec_, FreeTypeDeleter> face(raw_face);
  FT_Set_Pixel_Sizes(face.get(), 0, static_cast<FT_UInt>(pixel_size));
  line_height_px_ = static_cast<float>(face->size->metrics.height) / 64.0f;
  ascender_px_ = static_cast<float>(face->size->metrics.ascender) / 64.0f;

  // One row of glyphs, each in a cell of cell x cell pixels with a 1 px gutter.
  const int cell = pixel_size * 3 / 2 + 2;
  const int atlas_width = cell * static_cast<int>(glyphs_.size());
  std::vector<std::uint8_t> atlas(static_cast<std::size_t>(atlas_width) * cell, 0);
  for (int code = kFirst; code <= kLast; ++code) {
    if (FT_Load_Char(face.get(), static_cast<FT_ULong>(code), FT_LOAD_RENDER) != 0) continue;
    const FT_GlyphSlot slot = face->glyph;
    const FT_Bitmap& bitmap = slot->bitmap;
    const int x0 = (code - kFirst) * cell + 1;
    const int rows = std::min<int>(static_cast<int>(bitmap.rows), cell - 2);
    const int columns = std::min<int>(static_cast<int>(bitmap.width), cell - 2);
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < columns; ++c) {
        atlas[static_cast<std::size_t>(r + 1) * atlas_width + x0 + c] = bitmap.buffer[r * bitmap.pitch + c];
      }
    }
    Glyph& glyph = glyphs_[code - kFirst];
    glyph.u0 = static_cast<float>(x0) / atlas_width;
    glyph.u1 = static_cast<float>(x0 + columns) / atlas_width;
    glyph.v0 = 1.0f / cell;
    glyph.v1 = static_cast<float>(rows + 1) / cell;
    glyph.width_px = static_cast<float>(columns);
    glyph.height_px = static_cast<float>(rows);
    glyph.bearing_x_px = static_cast<float>(slot->bitmap_left);
    glyph.bearing_y_px = static_cast<float>(slot->bitmap_top);
    glyph.advance_px = static_cast<float>(slot->advance.x) / 64.0f;
  }
  glBindTexture(GL_TEXTURE_2D, texture_.id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlas_width, cell, 0, GL_RED, GL_UNSIGNED_BYTE, atlas.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

float GlyphAtlas::text_width_px(const std::string& line) const {
  float width_px = 0.0f;
  for (const char ch : line) {
    if (ch >= kFirst && ch <= kLast) width_px += glyphs_[ch - kFirst].advance_px;
  }
  return width_px;
}

void GlyphAtlas::layout(const std::vector<std::string>& lines, float left_px, float top_px,
                        std::vector<float>& xyuv) const {
  float baseline_px = top_px + ascender_px_;
  for (const std::string& line : lines) {
    float pen_px = left_px;
    for (const char ch : line) {
      if (ch < kFirst || ch > kLast) continue;
      const Glyph& g = glyphs_[ch - kFirst];
      // Whole-pixel glyph origins keep NEAREST sampling crisp.
      const float x0 = std::round(pen_px + g.bearing_x_px), y0 = std::round(baseline_px - g.bearing_y_px);
      const float x1 = x0 + g.width_px, y1 = y0 + g.height_px;
      pen_px += g.advance_px;
      if (g.width_px == 0.0f) continue;
      xyuv.insert(xyuv.end(), {x0, y0, g.u0, g.v0, x1, y0, g.u1, g.v0, x1, y1, g.u1, g.v1,
                               x0, y0, g.u0, g.v0, x1, y1, g.u1, g.v1, x0, y1, g.u0, g.v1});
    }
    baseline_px += line_height_px_;
  }
}

}  // namespace quadsim
