#include "tests/benchmark/video_decode.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <memory>
#include <stdexcept>

namespace rummage::testing {
namespace {

void Check(int code, const std::string& what) {
  if (code >= 0) return;
  char reason[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, reason, sizeof(reason));
  throw std::runtime_error(what + ": " + reason);
}

}  // namespace

DecodedVideo DecodeVideo(const std::string& path) {
  AVFormatContext* raw = nullptr;
  Check(avformat_open_input(&raw, path.c_str(), nullptr, nullptr), "cannot open " + path);
  std::unique_ptr<AVFormatContext, void (*)(AVFormatContext*)> format(raw, [](AVFormatContext* f) { avformat_close_input(&f); });
  Check(avformat_find_stream_info(format.get(), nullptr), "no stream info in " + path);
  const int index = av_find_best_stream(format.get(), AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  Check(index, "no video stream in " + path);
  const AVStream* stream = format->streams[index];
  const AVCodec* decoder = avcodec_find_decoder(stream->codecpar->codec_id);
  if (decoder == nullptr) throw std::runtime_error("no decoder for " + path);
  std::unique_ptr<AVCodecContext, void (*)(AVCodecContext*)> codec(avcodec_alloc_context3(decoder),
                                                                   [](AVCodecContext* c) { avcodec_free_context(&c); });
  Check(avcodec_parameters_to_context(codec.get(), stream->codecpar), "bad codec parameters");
  Check(avcodec_open2(codec.get(), decoder, nullptr), "cannot open the decoder");
  DecodedVideo video;
  video.codec = avcodec_get_name(stream->codecpar->codec_id);
  video.width = stream->codecpar->width;
  video.height = stream->codecpar->height;
  video.fps = av_q2d(stream->avg_frame_rate);
  video.duration_s = stream->duration * av_q2d(stream->time_base);
  std::unique_ptr<AVPacket, void (*)(AVPacket*)> packet(av_packet_alloc(), [](AVPacket* p) { av_packet_free(&p); });
  std::unique_ptr<AVFrame, void (*)(AVFrame*)> frame(av_frame_alloc(), [](AVFrame* f) { av_frame_free(&f); });
  const auto drain = [&] {
    while (avcodec_receive_frame(codec.get(), frame.get()) == 0) {
      uint64_t hash = 1469598103934665603ULL;  // FNV-1a over the luma plane
      for (int y = 0; y < frame->height; ++y) {
        const uint8_t* row = frame->data[0] + static_cast<ptrdiff_t>(y) * frame->linesize[0];
        for (int x = 0; x < frame->width; ++x) hash = (hash ^ row[x]) * 1099511628211ULL;
      }
      video.frame_hashes.push_back(hash);
    }
  };
  while (av_read_frame(format.get(), packet.get()) >= 0) {
    if (packet->stream_index == index) {
      Check(avcodec_send_packet(codec.get(), packet.get()), "cannot decode " + path);
      drain();
    }
    av_packet_unref(packet.get());
  }
  avcodec_send_packet(codec.get(), nullptr);
  drain();
  return video;
}

}  // namespace rummage::testing
