#include "env/mujoco/png_image.h"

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

RgbImage FramePanels(const Frame& frame, const mjModel* model) {
  const int w = frame.width, h = frame.height;
  RgbImage image{3 * w, h, std::vector<uint8_t>(static_cast<size_t>(9 * w * h), 0)};
  // Something was hit where the segmentation names a geom (the skybox is drawn at a finite depth, so the depth
  // alone cannot tell).
  const auto hit = [&](size_t p) { return frame.segmentation.empty() ? frame.depth[p] < 0.99f * static_cast<float>(
                                                                           model->vis.map.zfar * model->stat.extent)
                                                                     : frame.segmentation[p] >= 0; };
  float near = 1e9f;
  for (size_t p = 0; p < frame.depth.size(); ++p) {
    if (hit(p)) near = std::min(near, frame.depth[p]);
  }
  const float range = 1.0f;  // metres shown, from the nearest hit: a cupboard's depth then spans a third of it
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const size_t p = static_cast<size_t>(y * w + x);
      uint8_t* out = image.rgb.data() + 3 * static_cast<size_t>(y * 3 * w + x);
      std::copy_n(frame.rgb.data() + 3 * p, 3, out);
      uint8_t* depth = out + 3 * static_cast<size_t>(w);
      if (!hit(p)) {
        depth[2] = 60;
      } else {
        const float t = std::clamp((frame.depth[p] - near) / range, 0.0f, 1.0f);
        std::fill_n(depth, 3, static_cast<uint8_t>(255.0f - 215.0f * t));
      }
      uint8_t* segment = out + 6 * static_cast<size_t>(w);
      const int geom = frame.segmentation.empty() ? -1 : frame.segmentation[p];
      if (geom >= 0) {
        // A fixed, well-spread colour per body (golden-ratio hues would need HSV; a multiplicative hash will do).
        const uint32_t hash = static_cast<uint32_t>(model->geom_bodyid[geom] + 1) * 2654435761u;
        segment[0] = static_cast<uint8_t>(64 + (hash >> 24) % 192);
        segment[1] = static_cast<uint8_t>(64 + (hash >> 16) % 192);
        segment[2] = static_cast<uint8_t>(64 + (hash >> 8) % 192);
      }
    }
  }
  return image;
}

}  // namespace rummage
