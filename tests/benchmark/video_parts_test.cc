// The recorder's parts that need no renderer: the frame clock and the strip builder (benchmark/video/).
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "benchmark/video/frame_clock.h"
#include "benchmark/video/strip_builder.h"

namespace rummage {
namespace {

// How many frames are written once the clock stands where it does (as the recorder writes them).
int64_t FramesBy(const FrameClock& clock) {
  int64_t written = 0;
  while (clock.Due(written)) ++written;
  return written;
}

TEST(FrameClockTest, AFrameIsDueEveryOneOverFpsOfEpisodeTimeAndTheClockNeverGoesBack) {
  FrameClock clock(30);
  clock.Start(5.0);
  EXPECT_EQ(FramesBy(clock), 1);  // the first frame, at time 0
  clock.Advance(0.5);             // a look shown for half a second
  EXPECT_EQ(FramesBy(clock), 16);
  clock.SimulatedTo(5.1);  // physics: 0.1 s after the start
  EXPECT_NEAR(clock.time(), 0.6, 1e-12);
  EXPECT_EQ(FramesBy(clock), 19);
  clock.SimulatedTo(0.0);  // MuJoCo reset its time (diverged physics): the video does not move back
  EXPECT_NEAR(clock.time(), 0.6, 1e-12);
  clock.SimulatedTo(0.2);  // and counts on from the reset
  EXPECT_NEAR(clock.time(), 0.8, 1e-12);
  // Random advances: the frames written are always floor(time * fps) + 1.
  FrameClock random(24);
  uint64_t state = 7;
  for (int i = 0; i < 1000; ++i) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    random.Advance(static_cast<double>(state >> 40) / (1 << 24) * 0.1);
    EXPECT_EQ(FramesBy(random), static_cast<int64_t>(random.time() * 24 + 1e-6) + 1);
  }
}

// A w x h frame, bottom row first, whose pixel (x, y from the bottom) is (x, y, 7).
std::vector<uint8_t> Frame(int w, int h) {
  std::vector<uint8_t> pixels;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) pixels.insert(pixels.end(), {static_cast<uint8_t>(x), static_cast<uint8_t>(y), 7});
  }
  return pixels;
}

TEST(StripBuilderTest, KeptFramesAreHalvedFlippedAndLaidOutFourPixelsApart) {
  StripBuilder strip;
  EXPECT_EQ(strip.Strip(3).width, 0);  // nothing kept: an empty picture
  for (int k = 0; k < 5; ++k) strip.Keep(Frame(8, 6), 8, 6);
  ASSERT_EQ(strip.size(), 5u);
  const RgbImage three = strip.Strip(3);
  EXPECT_EQ(three.width, 3 * 4 + 2 * 4);
  EXPECT_EQ(three.height, 3);
  // Top-left pixel of the first frame: the mean of the top two rows' left 2 x 2 box (x 0-1, y 4-5 from the bottom).
  EXPECT_EQ(three.rgb[0], 0);  // (0 + 1 + 0 + 1) / 4
  EXPECT_EQ(three.rgb[1], 4);  // (4 + 4 + 5 + 5) / 4
  EXPECT_EQ(three.rgb[2], 7);
  EXPECT_EQ(three.rgb[3 * 4], 255);  // the gap is white
  EXPECT_EQ(strip.Strip(std::vector<size_t>{4, 9}).width, 4);  // picks past the last are left out
  EXPECT_EQ(strip.Strip(10).width, 5 * 4 + 4 * 4);             // at most what was kept
}

}  // namespace
}  // namespace rummage
