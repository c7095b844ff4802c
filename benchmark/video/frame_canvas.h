// The drawing surface of a video frame: MuJoCo camera views and MuJoCo's own 2-D primitives (mjr_rectangle,
// mjr_overlay) composed in one offscreen framebuffer, read back once per frame. It renders a private copy of the
// scene's model whose offscreen buffer is sized for the video (the world's own buffer is sized for its camera).
// An OpenGL context must be current on the calling thread.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "env/mujoco/mjcf_model.h"

namespace rummage {

struct Rgb {
  float r = 0, g = 0, b = 0;
};

class FrameCanvas {
 public:
  // Throws InputError when the frame is larger than OpenGL allows.
  FrameCanvas(const mjModel* model, int width, int height);
  ~FrameCanvas();
  FrameCanvas(const FrameCanvas&) = delete;
  FrameCanvas& operator=(const FrameCanvas&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  const mjModel* model() const { return model_.get(); }
  int text_height() const { return context_.charHeight; }  // of the normal font, pixels

  // Renders the scene's state through camera into rect (pixels, origin bottom left). Throws InputError if the scene
  // has more visual geoms than the buffer (the view would be incomplete).
  void DrawView(const mjData* data, const mjvCamera& camera, const mjrRect& rect);
  void Rectangle(const mjrRect& rect, const Rgb& colour, float alpha = 1.0f);
  // Text in a corner of rect (mjGRID_*) on MuJoCo's shaded background; text2 (may be empty) is a right-hand column.
  void Text(const mjrRect& rect, int corner, const std::string& text, const std::string& text2 = "",
            bool big = false);
  // Reads the whole frame: RGB24, bottom row first (OpenGL's order).
  const std::vector<uint8_t>& Read();
  const std::vector<uint8_t>& pixels() const { return pixels_; }

 private:
  int width_, height_;
  MjModelPtr model_;
  mjvScene scene_;
  mjvOption option_;
  mjrContext context_;
  std::vector<uint8_t> pixels_;
};

// A free camera that sees every cupboard (and the robot in front of them) from the front (-y), looking down a
// little.
mjvCamera OverviewCamera(const mjModel* model, const mjData* data, double aspect);
// Camera `id` of the model.
mjvCamera FixedCamera(int id);

}  // namespace rummage
