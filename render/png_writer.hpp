#pragma once
// PNG output through libpng: single images and numbered sequences.

#include <cstdint>
#include <filesystem>
#include <string>

#include "quadsim/render/image.hpp"

namespace quadsim {

// Writes an 8-bit RGB PNG. Throws RenderError naming the path; never leaves a partial file.
void write_png(const std::filesystem::path& file, const RgbImage& image);

// <directory>/<prefix>000000.png, <prefix>000001.png, ... in call order.
class PngSequenceWriter {
 public:
  // Creates the directory if needed; throws RenderError naming it if that fails.
  PngSequenceWriter(std::filesystem::path directory, std::string prefix = "frame_");

  // Writes the next frame and returns its path.
  std::filesystem::path write(const RgbImage& image);
  std::int64_t frames_written() const { return next_index_; }

 private:
  std::filesystem::path directory_;
  std::string prefix_;
  std::int64_t next_index_ = 0;
};

}  // namespace quadsim
