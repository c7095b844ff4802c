#include "env/media/png_image.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavutil/error.h>
#include <libavutil/frame.h>
}

#include <algorithm>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace rummage {
namespace {

struct CodecContextDeleter {
  void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
};
struct FrameDeleter {
  void operator()(AVFrame* f) const { av_frame_free(&f); }
};
struct PacketDeleter {
  void operator()(AVPacket* p) const { av_packet_free(&p); }
};

void Require(bool ok, const char* what) {
  if (!ok) throw std::runtime_error(std::string("PNG encoding failed: ") + what);
}

// An FFmpeg call's return code: 0 (or more) is success, a negative code fails with FFmpeg's reason.
void Check(int code, const char* what) {
  if (code >= 0) return;
  char reason[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, reason, sizeof(reason));
  throw std::runtime_error(std::string("PNG encoding failed: ") + what + ": " + reason);
}

}  // namespace

std::string EncodePng(const RgbImage& image) {
  Require(image.width > 0 && image.height > 0 &&
              image.rgb.size() == 3 * static_cast<size_t>(image.width) * static_cast<size_t>(image.height),
          "the image is empty or its pixels do not match its size");
  const AVCodec* codec = avcodec_find_encoder(AV_CODEC_ID_PNG);
  Require(codec != nullptr, "FFmpeg has no PNG encoder");
  std::unique_ptr<AVCodecContext, CodecContextDeleter> context(avcodec_alloc_context3(codec));
  Require(context != nullptr, "cannot allocate the encoder");
  context->width = image.width;
  context->height = image.height;
  context->pix_fmt = AV_PIX_FMT_RGB24;
  context->time_base = AVRational{1, 1};
  Check(avcodec_open2(context.get(), codec, nullptr), "cannot open the encoder");
  std::unique_ptr<AVFrame, FrameDeleter> frame(av_frame_alloc());
  Require(frame != nullptr, "cannot allocate the frame");
  frame->format = AV_PIX_FMT_RGB24;
  frame->width = image.width;
  frame->height = image.height;
  Check(av_frame_get_buffer(frame.get(), 0), "cannot allocate the frame's pixels");
  for (int row = 0; row < image.height; ++row) {  // FFmpeg pads its rows
    std::memcpy(frame->data[0] + static_cast<ptrdiff_t>(row) * frame->linesize[0],
                image.rgb.data() + static_cast<size_t>(row) * 3 * static_cast<size_t>(image.width),
                3 * static_cast<size_t>(image.width));
  }
  frame->pts = 0;
  Check(avcodec_send_frame(context.get(), frame.get()), "the encoder refused the frame");
  Check(avcodec_send_frame(context.get(), nullptr), "cannot flush the encoder");
  std::unique_ptr<AVPacket, PacketDeleter> packet(av_packet_alloc());
  Require(packet != nullptr, "cannot allocate a packet");
  std::string bytes;
  while (avcodec_receive_packet(context.get(), packet.get()) == 0) {
    bytes.append(reinterpret_cast<const char*>(packet->data), static_cast<size_t>(packet->size));
    av_packet_unref(packet.get());
  }
  Require(!bytes.empty(), "the encoder produced nothing");
  return bytes;
}

}  // namespace rummage
