#include "quadsim/render/png_writer.hpp"

#include <png.h>

#include <array>
#include <cstdio>
#include <system_error>

#include "quadsim/render/render_error.hpp"
#include "quadsim/world/output_file.hpp"

namespace quadsim {

void write_png(const std::filesystem::path& file, const RgbImage& image) {
  PendingFile pending(file);
  // libpng's simplified API reports errors by return value, so no setjmp/longjmp
  // crosses C++ frames.
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width_px);
  png.height = static_cast<png_uint_32>(image.height_px);
  png.format = PNG_FORMAT_RGB;
  const int ok =
      png_image_write_to_file(&png, pending.temp_path().c_str(), 0, image.rgb.data(), 3 * image.width_px, nullptr);
  if (ok == 0) {
    const std::string reason = png.message;
    png_image_free(&png);
    throw RenderError("cannot write " + file.string() + ": libpng: " + reason);
  }
  pending.commit();
}

PngSequenceWriter::PngSequenceWriter(std::filesystem::path directory, std::string prefix)
    : directory_(std::move(directory)), prefix_(std::move(prefix)) {
  create_output_directory(directory_);
}

std::filesystem::path PngSequenceWriter::write(const RgbImage& image) {
  std::array<char, 32> number{};
  std::snprintf(number.data(), number.size(), "%06lld", static_cast<long long>(next_index_));
  const std::filesystem::path file = directory_ / (prefix_ + number.data() + ".png");
  write_png(file, image);
  ++next_index_;
  return file;
}

}  // namespace quadsim
