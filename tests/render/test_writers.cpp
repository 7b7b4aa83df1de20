#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "quadsim/render/mp4_writer.hpp"
#include "quadsim/render/png_writer.hpp"
#include "quadsim/render/render_error.hpp"
#include "quadsim/world/output_file.hpp"
#include "render_fixture.hpp"

namespace quadsim {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 64, kHeight = 48, kFps = 30;

// A fresh, empty directory per test.
fs::path scratch_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("quadsim_render_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

RgbImage gradient_frame(int index) {
  RgbImage image{kWidth, kHeight, std::vector<std::uint8_t>(3 * kWidth * kHeight)};
  for (std::size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = static_cast<std::uint8_t>(i * 7 + index * 13);
  return image;
}

// The first decoded frame's planes, tightly packed, with its colour tags.
struct DecodedFrame {
  int width_px = 0;
  std::vector<std::uint8_t> luma, cb, cr;
  AVColorSpace colorspace = AVCOL_SPC_UNSPECIFIED;
  AVColorRange range = AVCOL_RANGE_UNSPECIFIED;

  // Display RGB (0..255) at a pixel through the inverse BT.601 limited-range matrix.
  Eigen::Vector3d rgb(int u_px, int v_px) const {
    const std::size_t chroma = static_cast<std::size_t>(v_px / 2) * (width_px / 2) + u_px / 2;
    const double y = (luma[static_cast<std::size_t>(v_px) * width_px + u_px] - 16.0) / 219.0;
    const double pb = (cb[chroma] - 128.0) / 224.0, pr = (cr[chroma] - 128.0) / 224.0;
    const double r = y + 2.0 * (1.0 - 0.299) * pr, b = y + 2.0 * (1.0 - 0.114) * pb;
    return 255.0 * Eigen::Vector3d(r, (y - 0.299 * r - 0.114 * b) / 0.587, b);
  }
};

struct DecodedVideo {
  int frames = 0;
  int width_px = 0, height_px = 0;
  double duration_s = 0.0;
  double fps = 0.0;
  std::string codec;
  DecodedFrame first;
};

std::vector<std::uint8_t> plane(const AVFrame& frame, int index, int width_px, int height_px) {
  std::vector<std::uint8_t> bytes;
  for (int v = 0; v < height_px; ++v) {
    const std::uint8_t* row = frame.data[index] + static_cast<std::ptrdiff_t>(v) * frame.linesize[index];
    bytes.insert(bytes.end(), row, row + width_px);
  }
  return bytes;
}

DecodedVideo decode(const fs::path& file) {
  DecodedVideo video;
  AVFormatContext* format = nullptr;
  EXPECT_EQ(avformat_open_input(&format, file.c_str(), nullptr, nullptr), 0);
  EXPECT_GE(avformat_find_stream_info(format, nullptr), 0);
  const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  EXPECT_GE(index, 0);
  const AVStream* stream = format->streams[index];
  const AVCodec* decoder = avcodec_find_decoder(stream->codecpar->codec_id);
  AVCodecContext* codec = avcodec_alloc_context3(decoder);
  avcodec_parameters_to_context(codec, stream->codecpar);
  EXPECT_EQ(avcodec_open2(codec, decoder, nullptr), 0);
  video.codec = decoder->name;
  video.duration_s = static_cast<double>(format->duration) / AV_TIME_BASE;
  video.fps = av_q2d(stream->avg_frame_rate);
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  const auto drain = [&] {
    while (avcodec_receive_frame(codec, frame) == 0) {
      if (video.frames == 0) {
        video.first = {frame->width,
                       plane(*frame, 0, frame->width, frame->height),
                       plane(*frame, 1, frame->width / 2, frame->height / 2),
                       plane(*frame, 2, frame->width / 2, frame->height / 2),
                       frame->colorspace,
                       frame->color_range};
      }
      ++video.frames;
      video.width_px = frame->width;
      video.height_px = frame->height;
      EXPECT_EQ(frame->format, AV_PIX_FMT_YUV420P);
    }
  };
  while (av_read_frame(format, packet) >= 0) {
    if (packet->stream_index == index) {
      avcodec_send_packet(codec, packet);
      drain();
    }
    av_packet_unref(packet);
  }
  avcodec_send_packet(codec, nullptr);
  drain();
  av_frame_free(&frame);
  av_packet_free(&packet);
  avcodec_free_context(&codec);
  avformat_close_input(&format);
  return video;
}

VideoSettings small_video() {
  VideoSettings settings;
  settings.width_px = kWidth;
  settings.height_px = kHeight;
  settings.fps = kFps;
  return settings;
}

std::vector<fs::path> files_in(const fs::path& dir) { return {fs::directory_iterator(dir), fs::directory_iterator()}; }

std::string file_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Mp4Writer, RoundTripHasEveryFrameAtTheRightSizeAndDuration) {
  const fs::path dir = scratch_dir("mp4");
  const fs::path file = dir / "flight.mp4";
  constexpr int kFrames = 45;
  {
    Mp4Writer writer(file, small_video());
    for (int i = 0; i < kFrames; ++i) writer.write(gradient_frame(i));
    EXPECT_FALSE(fs::exists(file)) << "the final name appears only when complete";
    writer.close();
  }
  const DecodedVideo video = decode(file);
  EXPECT_EQ(video.codec, "h264");
  EXPECT_EQ(video.frames, kFrames);
  EXPECT_EQ(video.width_px, kWidth);
  EXPECT_EQ(video.height_px, kHeight);
  EXPECT_NEAR(video.fps, kFps, 1e-9);
  EXPECT_NEAR(video.duration_s, double(kFrames) / kFps, 1.0 / kFps);
  // faststart: the index (moov) precedes the media data (mdat).
  const std::string bytes = file_bytes(file);
  EXPECT_LT(bytes.find("moov"), bytes.find("mdat"));
  EXPECT_EQ(files_in(dir).size(), 1u) << "no temporary left behind";
  fs::remove_all(dir);
}

TEST(Mp4Writer, RenderedFramesEncodeToo) {
  const fs::path dir = scratch_dir("mp4_rendered");
  Renderer& renderer = test::shared_renderer();
  CameraIntrinsics intrinsics = test::kSmallCamera;
  {
    VideoSettings settings = small_video();
    settings.width_px = intrinsics.width_px;
    settings.height_px = intrinsics.height_px;
    Mp4Writer writer(dir / "rendered.mp4", settings);
    SceneSnapshot snapshot = test::vehicle_at_known_pose();
    for (int i = 0; i < 10; ++i) {
      snapshot.focused().p_W.z() = 1.0 + 0.02 * i;
      renderer.draw(snapshot, intrinsics, test::overhead_camera());
      writer.write(renderer.read_rgb());
    }
  }
  EXPECT_EQ(decode(dir / "rendered.mp4").frames, 10);
  fs::remove_all(dir);
}

// Mean display RGB of the 8x8 block with top-left pixel (u, v).
Eigen::Vector3d block_mean(const std::function<Eigen::Vector3d(int, int)>& rgb_at, int u_px, int v_px) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int dv = 0; dv < 8; ++dv) {
    for (int du = 0; du < 8; ++du) sum += rgb_at(u_px + du, v_px + dv);
  }
  return sum / 64.0;
}

TEST(Mp4Writer, DecodedColoursAreTheRenderedOnes) {
  // Sky in the top rows, ground in the bottom rows, encoded with the default settings:
  // decoded through the colour matrix the file is tagged with, they come back as drawn.
  const fs::path dir = scratch_dir("mp4_colours");
  Renderer& renderer = test::shared_renderer();
  const CameraIntrinsics& intrinsics = test::kSmallCamera;
  renderer.draw(test::vehicle_at_known_pose(), intrinsics, test::horizon_camera());
  const RgbImage rendered = renderer.read_rgb();
  {
    VideoSettings settings;
    settings.width_px = intrinsics.width_px;
    settings.height_px = intrinsics.height_px;
    Mp4Writer writer(dir / "colours.mp4", settings);
    for (int i = 0; i < 3; ++i) writer.write(rendered);
  }
  const DecodedFrame decoded = decode(dir / "colours.mp4").first;
  EXPECT_EQ(decoded.colorspace, AVCOL_SPC_SMPTE170M);
  EXPECT_EQ(decoded.range, AVCOL_RANGE_MPEG);
  const auto rendered_rgb = [&](int u, int v) {
    const std::uint8_t* p = rendered.pixel(u, v);
    return Eigen::Vector3d(p[0], p[1], p[2]);
  };
  const auto decoded_rgb = [&](int u, int v) { return decoded.rgb(u, v); };
  for (const int v_px : {0, intrinsics.height_px - 8}) {
    for (int u_px = 0; u_px < intrinsics.width_px; u_px += 40) {
      const Eigen::Vector3d drawn = block_mean(rendered_rgb, u_px, v_px), seen = block_mean(decoded_rgb, u_px, v_px);
      EXPECT_LT((seen - drawn).cwiseAbs().maxCoeff(), 3.0) << "block at (" << u_px << ", " << v_px << "): drawn "
                                                           << drawn.transpose() << ", decoded " << seen.transpose();
    }
  }
  fs::remove_all(dir);
}

TEST(Mp4Writer, SameFramesGiveTheSameFileBytes) {
  // One x264 thread (the default) makes the encoder deterministic.
  const fs::path dir = scratch_dir("mp4_bytes");
  const auto encode = [&](const fs::path& file) {
    Mp4Writer writer(file, small_video());
    for (int i = 0; i < 20; ++i) writer.write(gradient_frame(i));
    writer.close();
    return file_bytes(file);
  };
  EXPECT_EQ(encode(dir / "first.mp4"), encode(dir / "second.mp4"));
  fs::remove_all(dir);
}

TEST(Mp4Writer, AnInterruptedRunStillLeavesAPlayableVideo) {
  const fs::path dir = scratch_dir("mp4_interrupted");
  const fs::path file = dir / "diverged.mp4";
  try {
    Mp4Writer writer(file, small_video());
    for (int i = 0; i < 12; ++i) writer.write(gradient_frame(i));
    throw std::runtime_error("simulation diverged");
  } catch (const std::runtime_error&) {
  }
  const DecodedVideo video = decode(file);
  EXPECT_EQ(video.frames, 12);
  EXPECT_NEAR(video.duration_s, 12.0 / kFps, 1.0 / kFps);
  fs::remove_all(dir);
}

void expect_unwritable(const fs::path& file) {
  try {
    Mp4Writer writer(file, small_video());
    FAIL() << "expected an error for " << file;
  } catch (const std::runtime_error& error) {  // OutputError for the path, RenderError from FFmpeg
    EXPECT_NE(std::string(error.what()).find(file.string()), std::string::npos) << error.what();
  }
  EXPECT_FALSE(fs::exists(file));
}

TEST(Mp4Writer, UnwritablePathGivesAnErrorNamingItAndLeavesNoFile) {
  expect_unwritable("/nonexistent_quadsim_dir/out.mp4");
  expect_unwritable("/proc/quadsim_out.mp4");  // not creatable even as root
  const fs::path dir = scratch_dir("mp4_unwritable");
  EXPECT_THROW(Mp4Writer(dir, small_video()), OutputError);  // the path is a directory
  EXPECT_TRUE(fs::is_directory(dir));
  EXPECT_TRUE(files_in(dir).empty());
  fs::remove_all(dir);
}

TEST(Mp4Writer, RejectsOddSizesMismatchedFramesAndEmptyVideos) {
  const fs::path dir = scratch_dir("mp4_sizes");
  VideoSettings odd = small_video();
  odd.width_px = 63;
  EXPECT_THROW(Mp4Writer(dir / "odd.mp4", odd), RenderError);
  EXPECT_TRUE(files_in(dir).empty());
  Mp4Writer writer(dir / "ok.mp4", small_video());
  EXPECT_THROW(writer.write(RgbImage{32, 24, std::vector<std::uint8_t>(32 * 24 * 3)}), RenderError);
  EXPECT_THROW(writer.close(), RenderError);  // no frames: nothing to claim success with
  EXPECT_TRUE(files_in(dir).empty());
  fs::remove_all(dir);
}

TEST(PngWriter, SequenceRoundTripsThroughLibpng) {
  const fs::path dir = scratch_dir("png") / "frames";
  PngSequenceWriter writer(dir);
  const RgbImage first = gradient_frame(0);
  const fs::path written = writer.write(first);
  writer.write(gradient_frame(1));
  EXPECT_EQ(written, dir / "frame_000000.png");
  EXPECT_TRUE(fs::exists(dir / "frame_000001.png"));
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  ASSERT_NE(png_image_begin_read_from_file(&png, written.c_str()), 0);
  png.format = PNG_FORMAT_RGB;
  std::vector<std::uint8_t> pixels(PNG_IMAGE_SIZE(png));
  ASSERT_NE(png_image_finish_read(&png, nullptr, pixels.data(), 0, nullptr), 0);
  EXPECT_EQ(static_cast<int>(png.width), kWidth);
  EXPECT_EQ(static_cast<int>(png.height), kHeight);
  EXPECT_EQ(pixels, first.rgb);
  fs::remove_all(dir.parent_path());
}

TEST(PngWriter, UnwritablePathGivesAnErrorNamingIt) {
  const fs::path file = "/nonexistent_quadsim_dir/frame.png";
  try {
    write_png(file, gradient_frame(0));
    FAIL() << "expected OutputError";
  } catch (const OutputError& error) {
    EXPECT_NE(std::string(error.what()).find(file.string()), std::string::npos) << error.what();
  }
  EXPECT_THROW(PngSequenceWriter("/proc/quadsim_frames"), OutputError);
}

}  // namespace
}  // namespace quadsim
