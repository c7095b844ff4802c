// Renders a MuJoCo camera offscreen (an EglContext must be current): colour, metric depth and segmentation for
// pictures, or depth and segmentation from one flat-shaded pass for perception.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <vector>

namespace rummage {

struct Frame {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;          // row-major, row 0 at the top, 3 bytes per pixel; empty from a perception pass
  std::vector<float> depth;          // metres along the camera's optical axis; far plane where nothing was hit
  std::vector<int32_t> segmentation; // MuJoCo geom id per pixel, -1 for background and non-geom elements
};

// Room for every geom and site of the model (and decorations), so no object is silently left out of a view.
int SceneCapacity(const mjModel* model);
// Throws InputError if mjv_updateScene filled the scene's buffer: the view would be incomplete.
void RequireCompleteScene(const mjvScene& scene);

class OffscreenRenderer {
 public:
  // How the OpenGL buffers are made: as the model says (multisampled, with a shadow map), or for perception:
  // single-sampled (depth at pixel centres, as the back-projection assumes; a multisampled buffer's resolved depth
  // differs by up to 0.2 mm) and without a shadow map (nothing casts shadows in a segmentation pass).
  enum class Buffers { kAsModel, kPerception };
  // width x height must fit in the model's offscreen buffer (<visual><global offwidth offheight/>); throws
  // InputError("mjcf", "visual.global", ...) otherwise.
  OffscreenRenderer(const mjModel* model, int width, int height, Buffers buffers = Buffers::kAsModel);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // A picture: renders camera `camera` (model camera id) for the state in data with every effect on (lights,
  // shadows, reflections, skybox), then segmentation in a second pass; fills frame (reusing its buffers).
  void Render(const mjData* data, int camera, Frame* frame, bool with_segmentation = true);
  // Perception: depth and segmentation from MuJoCo's segmentation pass alone (flat colours, no lighting, shadows,
  // reflections or skybox; it writes the depth buffer like any pass), read back together; frame->rgb is left empty.
  // Geoms g with hidden[g] != 0 are left out of the scene (hidden may be null: all are drawn).
  void RenderPerception(const mjData* data, int camera, Frame* frame, const std::vector<uint8_t>* hidden = nullptr);
  // The same from any camera (a free one: what a video's view shows).
  void RenderPerception(const mjData* data, const mjvCamera& camera, Frame* frame,
                        const std::vector<uint8_t>* hidden = nullptr);
  // The same without conversions: what a bare mjr_render + mjr_readPixels loop costs (the benchmark baseline).
  void RenderRaw(const mjData* data, int camera);

  double znear() const { return znear_; }
  double zfar() const { return zfar_; }

 private:
  void Draw(const mjData* data, int camera, bool segmentation, const std::vector<uint8_t>* hidden = nullptr);
  void Draw(const mjData* data, const mjvCamera& camera, bool segmentation, const std::vector<uint8_t>* hidden);
  void ReadDepth(Frame* frame) const;         // raw_depth_ -> frame->depth, metres, row 0 at the top
  void ReadSegmentation(Frame* frame) const;  // raw_rgb_ (segmentation colours) -> frame->segmentation

  const mjModel* model_;
  int width_, height_;
  double znear_, zfar_;
  mjvScene scene_;
  mjvCamera camera_;
  mjvOption option_;
  mjrContext context_;
  std::vector<uint8_t> raw_rgb_;
  std::vector<float> raw_depth_;
};

}  // namespace rummage
