#include "quadsim/render/mp4_writer.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <array>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "quadsim/render/render_error.hpp"
#include "quadsim/world/output_file.hpp"

namespace quadsim {
namespace {

std::string av_message(int code) {
  std::array<char, AV_ERROR_MAX_STRING_SIZE> text{};
  av_strerror(code, text.data(), text.size());
  return text.data();
}

struct FormatDeleter {
  void operator()(AVFormatContext* format) const {
    if (format->pb != nullptr) avio_closep(&format->pb);
    avformat_free_context(format);
  }
};
struct CodecDeleter {
  void operator()(AVCodecContext* codec) const { avcodec_free_context(&codec); }
};
struct FrameDeleter {
  void operator()(AVFrame* frame) const { av_frame_free(&frame); }
};
struct PacketDeleter {
  void operator()(AVPacket* packet) const { av_packet_free(&packet); }
};
struct ScaleDeleter {
  void operator()(SwsContext* scale) const { sws_freeContext(scale); }
};

}  // namespace

struct Mp4Writer::Encoder {
  VideoSettings settings;
  PendingFile file;
  std::unique_ptr<AVFormatContext, FormatDeleter> format;
  std::unique_ptr<AVCodecContext, CodecDeleter> codec;
  std::unique_ptr<AVFrame, FrameDeleter> yuv;
  std::unique_ptr<AVPacket, PacketDeleter> packet;
  std::unique_ptr<SwsContext, ScaleDeleter> scale;
  AVStream* stream = nullptr;

  std::mutex mutex;
  std::condition_variable changed;
  std::deque<RgbImage> queue;
  bool closing = false;
  std::exception_ptr failure;
  std::thread worker;
  std::int64_t next_pts = 0;
  bool open = true;

  Encoder(std::filesystem::path path, VideoSettings video) : settings(std::move(video)), file(std::move(path)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw RenderError("cannot write " + file.final_path().string() + ": " + what);
  }
  void check(int code, const char* what) const {
    if (code < 0) fail(std::string(what) + ": " + av_message(code));
  }

  void start() {
    // libx264 prints a statistics block per video at INFO level; keep stderr for warnings.
    if (av_log_get_level() > AV_LOG_WARNING) av_log_set_level(AV_LOG_WARNING);
    if (settings.width_px <= 0 || settings.height_px <= 0 || settings.width_px % 2 != 0 ||
        settings.height_px % 2 != 0) {
      fail("video size must be positive and even for yuv420p, got " + std::to_string(settings.width_px) + "x" +
           std::to_string(settings.height_px));
    }
    if (settings.fps <= 0) fail("fps must be > 0");
    AVFormatContext* raw_format = nullptr;
    // The temporary name does not end in .mp4, so name the muxer explicitly.
    check(avformat_alloc_output_context2(&raw_format, nullptr, "mp4", file.temp_path().c_str()),
          "allocating the MP4 muxer");
    format.reset(raw_format);
    check(avio_open(&format->pb, file.temp_path().c_str(), AVIO_FLAG_WRITE), "opening the file");

    const AVCodec* h264 = avcodec_find_encoder_by_name("libx264");
    if (h264 == nullptr) fail("FFmpeg's libavcodec was built without libx264");
    stream = avformat_new_stream(format.get(), nullptr);
    codec.reset(avcodec_alloc_context3(h264));
    if (stream == nullptr || !codec) fail("out of memory");
    codec->width = settings.width_px;
    codec->height = settings.height_px;
    codec->time_base = AVRational{1, settings.fps};
    codec->framerate = AVRational{settings.fps, 1};
    codec->pix_fmt = AV_PIX_FMT_YUV420P;
    codec->gop_size = 2 * settings.fps;
    codec->thread_count = settings.encoder_threads;
    codec->color_range = AVCOL_RANGE_MPEG;
    codec->colorspace = AVCOL_SPC_SMPTE170M;  // swscale's default RGB->YUV matrix (BT.601)
    if (format->oformat->flags & AVFMT_GLOBALHEADER) codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    check(av_opt_set(codec->priv_data, "preset", settings.preset.c_str(), 0), "setting the x264 preset");
    check(av_opt_set_int(codec->priv_data, "crf", settings.crf, 0), "setting the x264 crf");
    check(avcodec_open2(codec.get(), h264, nullptr), "opening libx264");
    check(avcodec_parameters_from_context(stream->codecpar, codec.get()), "copying codec parameters");
    stream->time_base = codec->time_base;
    stream->avg_frame_rate = codec->framerate;

    AVDictionary* options = nullptr;
    av_dict_set(&options, "movflags", "+faststart", 0);  // index first: plays while streaming
    const int header = avformat_write_header(format.get(), &options);
    av_dict_free(&options);
    check(header, "writing the MP4 header");

    yuv.reset(av_frame_alloc());
    packet.reset(av_packet_alloc());
    if (!yuv || !packet) fail("out of memory");
    yuv->format = AV_PIX_FMT_YUV420P;
    yuv->width = settings.width_px;
    yuv->height = settings.height_px;
    check(av_frame_get_buffer(yuv.get(), 0), "allocating a frame");
    scale.reset(sws_getContext(settings.width_px, settings.height_px, AV_PIX_FMT_RGB24, settings.width_px,
                               settings.height_px, AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr, nullptr, nullptr));
    if (!scale) fail("no swscale conversion RGB24 -> YUV420P");
    worker = std::thread([this] { run(); });
  }

  // Sends one frame (nullptr flushes) and writes every packet the encoder has ready.
  void encode(const AVFrame* frame) {
    check(avcodec_send_frame(codec.get(), frame), "encoding");
    for (;;) {
      const int received = avcodec_receive_packet(codec.get(), packet.get());
      if (received == AVERROR(EAGAIN) || received == AVERROR_EOF) return;
      check(received, "encoding");
      if (packet->duration == 0) packet->duration = 1;  // one frame, so the last frame has a length too
      av_packet_rescale_ts(packet.get(), codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(av_interleaved_write_frame(format.get(), packet.get()), "writing");
    }
  }

  void encode_rgb(const RgbImage& image) {
    check(av_frame_make_writable(yuv.get()), "allocating a frame");
    const std::uint8_t* source[] = {image.rgb.data()};
    const int source_stride[] = {3 * image.width_px};
    sws_scale(scale.get(), source, source_stride, 0, image.height_px, yuv->data, yuv->linesize);
    yuv->pts = next_pts++;
    encode(yuv.get());
  }

  void run() {
    for (;;) {
      std::optional<RgbImage> image;
      {
        std::unique_lock lock(mutex);
        changed.wait(lock, [this] { return !queue.empty() || closing; });
        if (queue.empty()) return;
        image = std::move(queue.front());
        queue.pop_front();
      }
      changed.notify_all();
      try {
        encode_rgb(*image);
      } catch (...) {
        std::lock_guard lock(mutex);
        failure = std::current_exception();
        queue.clear();
        changed.notify_all();
        return;
      }
    }
  }

  void push(RgbImage image) {
    std::unique_lock lock(mutex);
    changed.wait(lock, [this] { return queue.size() < settings.queue_frames || failure; });
    if (failure) std::rethrow_exception(failure);
    queue.push_back(std::move(image));
    lock.unlock();
    changed.notify_all();
  }

  void finish() {
    if (!open) return;
    open = false;
    {
      std::lock_guard lock(mutex);
      closing = true;
    }
    changed.notify_all();
    worker.join();
    if (failure) {
      file.discard();
      std::rethrow_exception(failure);
    }
    if (next_pts == 0) {
      file.discard();
      fail("no frames were written");
    }
    try {
      encode(nullptr);
      check(av_write_trailer(format.get()), "writing the MP4 index");
      check(avio_closep(&format->pb), "closing the file");
    } catch (...) {
      file.discard();
      throw;
    }
    file.commit();
  }
};

Mp4Writer::Mp4Writer(std::filesystem::path file, VideoSettings settings)
    : encoder_(std::make_unique<Encoder>(std::move(file), std::move(settings))) {
  encoder_->start();
}

Mp4Writer::~Mp4Writer() {
  try {
    close();
  } catch (...) {
    // close() already removed the partial file; a destructor cannot report more.
  }
}

void Mp4Writer::write(RgbImage frame) {
  if (!encoder_->open) throw RenderError("cannot write " + path().string() + ": the writer is closed");
  if (frame.width_px != encoder_->settings.width_px || frame.height_px != encoder_->settings.height_px) {
    throw RenderError("cannot write " + path().string() + ": frame is " + std::to_string(frame.width_px) + "x" +
                      std::to_string(frame.height_px) + ", video is " + std::to_string(encoder_->settings.width_px) +
                      "x" + std::to_string(encoder_->settings.height_px));
  }
  encoder_->push(std::move(frame));
  ++frames_;
}

void Mp4Writer::close() { encoder_->finish(); }

const std::filesystem::path& Mp4Writer::path() const { return encoder_->file.final_path(); }

}  // namespace quadsim
