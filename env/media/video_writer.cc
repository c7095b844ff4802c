#include "env/media/video_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <fmt/format.h>

#include <atomic>
#include <mutex>
#include <cstdio>
#include <filesystem>

#include "core/error.h"

namespace rummage {

namespace {

std::string Reason(int code) {
  char reason[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, reason, sizeof(reason));
  return reason;
}

bool IsPreset(const std::string& p) {
  for (const char* known : {"ultrafast", "superfast", "veryfast", "faster", "fast", "medium", "slow", "slower",
                            "veryslow"}) {
    if (p == known) return true;
  }
  return false;
}

}  // namespace

std::optional<OptionProblem> VideoOptions::Problem() const {
  if (width < 16 || width > 3840 || width % 2 != 0) return OptionProblem{"width", "video width must be even, in [16, 3840]"};
  if (height < 16 || height > 2160 || height % 2 != 0) {
    return OptionProblem{"height", "video height must be even, in [16, 2160]"};
  }
  if (fps < 1 || fps > 240) return OptionProblem{"fps", "video frame rate must be in [1, 240] frames per second"};
  if (crf < 0 || crf > 51) return OptionProblem{"crf", "video quality (crf) must be in [0, 51]"};
  if (codec != "auto" && codec != "h264" && codec != "mpeg4") {
    return OptionProblem{"codec", "video codec must be auto, h264 or mpeg4 (not '" + codec + "')"};
  }
  if (!IsPreset(preset)) {
    return OptionProblem{"preset", "video preset must be one of ultrafast ... veryslow (not '" + preset + "')"};
  }
  return std::nullopt;
}

std::string PartialVideoPath(const std::string& path) {
  const std::filesystem::path p(path);
  return (p.parent_path() / ("." + p.filename().string() + ".partial")).string();
}

struct VideoWriter::Ffmpeg {
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  bool file_open = false, header_written = false;

  ~Ffmpeg() {
    sws_freeContext(sws);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (format != nullptr && file_open) avio_closep(&format->pb);
    avformat_free_context(format);
  }
};

VideoWriter::VideoWriter(std::string path, const VideoOptions& options)
    : path_(std::move(path)), temporary_(PartialVideoPath(path_)), options_(options), ff_(std::make_unique<Ffmpeg>()) {
  ThrowIfProblem(options_.Problem(), path_);
  // libx264 reports its settings and statistics on stderr at FFmpeg's default level, and FFmpeg its own lines
  // before ours: errors are ours to report, from the return codes (once per process, as the level is global).
  static std::once_flag quiet;
  std::call_once(quiet, [] {
    if (av_log_get_level() == AV_LOG_INFO) av_log_set_level(AV_LOG_QUIET);
  });
  const auto check = [&](int code, const char* what) {
    if (code < 0) throw InputError(path_, "", std::string(what) + ": " + Reason(code));
  };
  const AVCodec* encoder = nullptr;
  if (options_.codec != "mpeg4") {
    encoder = avcodec_find_encoder(AV_CODEC_ID_H264);
    if (encoder == nullptr && options_.codec == "h264") {
      throw InputError(path_, "codec", "this libavcodec has no H.264 encoder (use codec auto or mpeg4)");
    }
    if (encoder == nullptr) {
      static std::atomic<bool> told{false};
      if (!told.exchange(true)) {
        fmt::print(stderr, "rummage: this libavcodec has no H.264 encoder; videos are MPEG-4 Part 2 instead\n");
      }
    }
  }
  if (encoder == nullptr) encoder = avcodec_find_encoder(AV_CODEC_ID_MPEG4);
  if (encoder == nullptr) throw InputError(path_, "codec", "this libavcodec has neither an H.264 nor an MPEG-4 encoder");
  codec_ = encoder->id == AV_CODEC_ID_H264 ? "h264" : "mpeg4";

  check(avformat_alloc_output_context2(&ff_->format, nullptr, "mp4", temporary_.c_str()), "cannot make an MP4 file");
  ff_->codec = avcodec_alloc_context3(encoder);
  ff_->frame = av_frame_alloc();
  ff_->packet = av_packet_alloc();
  if (ff_->codec == nullptr || ff_->frame == nullptr || ff_->packet == nullptr) {
    throw InputError(path_, "", "cannot allocate the video encoder");
  }
  AVCodecContext* c = ff_->codec;
  c->width = options_.width;
  c->height = options_.height;
  c->pix_fmt = AV_PIX_FMT_YUV420P;
  c->time_base = AVRational{1, options_.fps};
  c->framerate = AVRational{options_.fps, 1};
  c->gop_size = 2 * options_.fps;  // a key frame every 2 s, so players can seek
  // One encoder thread: the same frames then give the same bytes, and the renderer has the other cores.
  c->thread_count = 1;
  if (codec_ == "h264") {
    av_opt_set(c->priv_data, "preset", options_.preset.c_str(), 0);
    av_opt_set_int(c->priv_data, "crf", options_.crf, 0);
  } else {
    c->flags |= AV_CODEC_FLAG_QSCALE;  // constant quality: q 2 (best) .. 31 (worst), from the crf scale
    c->global_quality = FF_QP2LAMBDA * (2 + options_.crf * 29 / 51);
  }
  if (ff_->format->oformat->flags & AVFMT_GLOBALHEADER) c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  check(avcodec_open2(c, encoder, nullptr), "cannot open the video encoder");
  ff_->stream = avformat_new_stream(ff_->format, nullptr);
  if (ff_->stream == nullptr) throw InputError(path_, "", "cannot add a video stream");
  ff_->stream->time_base = c->time_base;
  check(avcodec_parameters_from_context(ff_->stream->codecpar, c), "cannot describe the video stream");

  ff_->frame->format = c->pix_fmt;
  ff_->frame->width = c->width;
  ff_->frame->height = c->height;
  check(av_frame_get_buffer(ff_->frame, 0), "cannot allocate a video frame");
  ff_->sws = sws_getContext(c->width, c->height, AV_PIX_FMT_RGB24, c->width, c->height, AV_PIX_FMT_YUV420P,
                            SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (ff_->sws == nullptr) throw InputError(path_, "", "cannot make the RGB to YUV converter");

  const int opened = avio_open(&ff_->format->pb, temporary_.c_str(), AVIO_FLAG_WRITE);
  if (opened < 0) throw InputError(path_, "", "cannot write the video: " + Reason(opened));
  ff_->file_open = true;
  const int header = avformat_write_header(ff_->format, nullptr);
  if (header < 0) {
    Close();
    throw InputError(path_, "", "cannot write the video: " + Reason(header));
  }
  ff_->header_written = true;
}

VideoWriter::~VideoWriter() {
  if (!finished_) Close();
}

void VideoWriter::Close() {
  if (ff_ && ff_->file_open) {
    avio_closep(&ff_->format->pb);
    ff_->file_open = false;
  }
  std::remove(temporary_.c_str());
}

void VideoWriter::Drain(bool flush) {
  if (flush) avcodec_send_frame(ff_->codec, nullptr);
  for (;;) {
    const int got = avcodec_receive_packet(ff_->codec, ff_->packet);
    if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return;
    if (got < 0) throw InputError(path_, "", "the video encoder failed: " + Reason(got));
    ff_->packet->duration = 1;  // one frame: without it the muxer gives the last frame no time
    av_packet_rescale_ts(ff_->packet, ff_->codec->time_base, ff_->stream->time_base);
    ff_->packet->stream_index = ff_->stream->index;
    const int written = av_interleaved_write_frame(ff_->format, ff_->packet);  // takes the packet's data
    if (written < 0) throw InputError(path_, "", "cannot write the video: " + Reason(written));
  }
}

void VideoWriter::AddFrame(const uint8_t* rgb, int stride, bool bottom_up) {
  if (finished_) throw InputError(path_, "", "frame added to a finished video");
  const int made_writable = av_frame_make_writable(ff_->frame);
  if (made_writable < 0) throw InputError(path_, "", "cannot reuse the video frame: " + Reason(made_writable));
  // A bottom-up image is read from its last row with a negative stride, which flips it for free.
  const uint8_t* source[1] = {bottom_up ? rgb + static_cast<ptrdiff_t>(options_.height - 1) * stride : rgb};
  const int strides[1] = {bottom_up ? -stride : stride};
  sws_scale(ff_->sws, source, strides, 0, options_.height, ff_->frame->data, ff_->frame->linesize);
  ff_->frame->pts = frames_++;
  const int sent = avcodec_send_frame(ff_->codec, ff_->frame);
  if (sent < 0) throw InputError(path_, "", "the video encoder refused a frame: " + Reason(sent));
  Drain(false);
}

void VideoWriter::Finish() { FinishAs(path_); }

void VideoWriter::FinishAs(const std::string& path) {
  if (finished_) return;
  Drain(true);
  const int trailer = av_write_trailer(ff_->format);
  if (trailer < 0) throw InputError(path_, "", "cannot finish the video: " + Reason(trailer));
  avio_closep(&ff_->format->pb);
  ff_->file_open = false;
  finished_ = true;  // whatever happens next, the encoder and the file are done
  std::error_code error;
  std::filesystem::rename(temporary_, path, error);
  if (error) {
    std::remove(temporary_.c_str());
    throw InputError(path, "", "cannot write the video: " + error.message());
  }
  path_ = path;
}

}  // namespace rummage
