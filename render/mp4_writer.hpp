#pragma once
// H.264 MP4 through FFmpeg's libraries (libx264, yuv420p, +faststart). Frames are
// encoded on a worker thread fed by a bounded queue, so rendering the next frame
// overlaps colour conversion and encoding of the previous ones.
//
// The file appears at its path only when finalised (written under a temporary name in
// the same directory, then renamed). Finalising happens in close() or, failing that, in
// the destructor: a run that throws or diverges half-way still leaves a playable MP4 of
// every frame written so far. If encoding fails, or no frame was written, no file is left.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "quadsim/render/image.hpp"

namespace quadsim {

// The defaults are measured on a 2-core machine (docs/render.md, "Video encoding"):
// superfast at CRF 23 gives the SSIM and PSNR of veryfast at CRF 20 for half the encoder
// CPU, in a file 30 % larger.
struct VideoSettings {
  int width_px = 1280;               // even (4:2:0 chroma subsampling)
  int height_px = 720;               // even
  int fps = 30;                      // frames per second of video and of sim time
  int crf = 23;                      // x264 constant rate factor: 0 lossless .. 51 worst [-]
  std::string preset = "superfast";  // x264 speed preset
  // x264 threads; 0 lets x264 choose (1.5 per core). One is fastest while the renderer's
  // rasteriser threads keep every core busy, and makes the file's bytes reproducible.
  int encoder_threads = 1;
  std::size_t queue_frames = 6;  // frames buffered between renderer and encoder
};

class Mp4Writer {
 public:
  // Opens the output and starts the encoder. Throws RenderError naming `file` if it cannot
  // be written, or if the settings are invalid or libx264 is missing.
  Mp4Writer(std::filesystem::path file, VideoSettings settings);
  ~Mp4Writer();  // close() if still open; errors are swallowed (and leave no file)
  Mp4Writer(const Mp4Writer&) = delete;
  Mp4Writer& operator=(const Mp4Writer&) = delete;

  // Queues one frame (waits while the queue is full). Its pts is the number of frames
  // written before it. Throws RenderError if the size differs or the encoder failed.
  void write(RgbImage frame);
  // Flushes the encoder, writes the index (moved to the front), renames into place.
  // Idempotent. Throws RenderError (and removes the partial output) on failure.
  void close();

  std::int64_t frames_written() const { return frames_; }
  const std::filesystem::path& path() const;

 private:
  struct Encoder;
  std::unique_ptr<Encoder> encoder_;
  std::int64_t frames_ = 0;
};

}  // namespace quadsim
