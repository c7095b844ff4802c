// PNG encoding round-trips through FFmpeg's own PNG decoder, pixel for pixel.
#include "env/media/png_image.h"

#include <gtest/gtest.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavutil/frame.h>
}

#include "core/random.h"

namespace rummage {
namespace {

RgbImage Decode(const std::string& png) {
  const AVCodec* codec = avcodec_find_decoder(AV_CODEC_ID_PNG);
  AVCodecContext* context = avcodec_alloc_context3(codec);
  EXPECT_EQ(avcodec_open2(context, codec, nullptr), 0);
  AVPacket* packet = av_packet_alloc();
  packet->data = reinterpret_cast<uint8_t*>(const_cast<char*>(png.data()));
  packet->size = static_cast<int>(png.size());
  AVFrame* frame = av_frame_alloc();
  RgbImage image;
  if (avcodec_send_packet(context, packet) == 0 && avcodec_receive_frame(context, frame) == 0) {
    EXPECT_EQ(frame->format, AV_PIX_FMT_RGB24);
    image.width = frame->width;
    image.height = frame->height;
    for (int row = 0; row < frame->height; ++row) {
      const uint8_t* line = frame->data[0] + static_cast<ptrdiff_t>(row) * frame->linesize[0];
      image.rgb.insert(image.rgb.end(), line, line + 3 * frame->width);
    }
  }
  av_frame_free(&frame);
  packet->data = nullptr;
  packet->size = 0;
  av_packet_free(&packet);
  avcodec_free_context(&context);
  return image;
}

TEST(PngImageTest, RoundTripsThroughFfmpegsDecoder) {
  Rng rng(5);
  for (const auto& [w, h] : {std::pair{1, 1}, std::pair{7, 3}, std::pair{161, 120}}) {
    RgbImage image{w, h, std::vector<uint8_t>(static_cast<size_t>(3 * w * h))};
    for (uint8_t& byte : image.rgb) byte = static_cast<uint8_t>(rng.Below(256));
    const RgbImage back = Decode(EncodePng(image));
    EXPECT_EQ(back.width, w);
    EXPECT_EQ(back.height, h);
    EXPECT_EQ(back.rgb, image.rgb) << w << "x" << h;
  }
}

}  // namespace
}  // namespace rummage
