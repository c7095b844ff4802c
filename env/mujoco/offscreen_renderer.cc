#include "env/mujoco/offscreen_renderer.h"

#include <algorithm>

#include "core/error.h"

namespace rummage {

int SceneCapacity(const mjModel* model) { return std::max(2000, 2 * (model->ngeom + model->nsite) + 100); }

void RequireCompleteScene(const mjvScene& scene) {
  if (scene.ngeom >= scene.maxgeom) {
    throw InputError("mujoco scene", "geoms", "more visual geoms than the renderer's buffer of " +
                                                  std::to_string(scene.maxgeom) + ": the view would be incomplete");
  }
}

OffscreenRenderer::OffscreenRenderer(const mjModel* model, int width, int height, Buffers buffers)
    : model_(model), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width > model->vis.global.offwidth || height > model->vis.global.offheight) {
    throw InputError("mjcf", "visual.global",
                     "offscreen buffer " + std::to_string(model->vis.global.offwidth) + "x" +
                         std::to_string(model->vis.global.offheight) + " is smaller than the requested " +
                         std::to_string(width) + "x" + std::to_string(height) + " frame");
  }
  // Metric depth from the buffer needs the clip planes MuJoCo uses: znear and zfar scaled by the model extent.
  znear_ = model->vis.map.znear * model->stat.extent;
  zfar_ = model->vis.map.zfar * model->stat.extent;
  mjv_defaultScene(&scene_);
  mjv_defaultCamera(&camera_);
  mjv_defaultOption(&option_);
  mjr_defaultContext(&context_);
  mjv_makeScene(model, &scene_, SceneCapacity(model));
  // mjr_makeContext reads the buffer settings from the model: a shallow copy (sharing the model's arrays) carries
  // the perception settings without copying the model.
  mjModel settings = *model;
  if (buffers == Buffers::kPerception) {
    settings.vis.quality.offsamples = 0;
    settings.vis.quality.shadowsize = 0;
  }
  mjr_makeContext(&settings, &context_, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    throw InputError("EGL", "offscreen", "the OpenGL context has no offscreen framebuffer");
  }
  raw_rgb_.resize(static_cast<size_t>(width) * height * 3);
  raw_depth_.resize(static_cast<size_t>(width) * height);
}

OffscreenRenderer::~OffscreenRenderer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

namespace {
mjvCamera ModelCamera(int id) {
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  camera.type = mjCAMERA_FIXED;
  camera.fixedcamid = id;
  return camera;
}
}  // namespace

void OffscreenRenderer::Draw(const mjData* data, int camera, bool segmentation, const std::vector<uint8_t>* hidden) {
  Draw(data, ModelCamera(camera), segmentation, hidden);
}

void OffscreenRenderer::Draw(const mjData* data, const mjvCamera& camera, bool segmentation,
                             const std::vector<uint8_t>* hidden) {
  camera_ = camera;
  mjv_updateScene(model_, const_cast<mjData*>(data), &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  RequireCompleteScene(scene_);
  if (hidden != nullptr) {  // compact the scene's geom list; segmentation colours index the compacted list
    // (mjv_updateScene sets every geom's segid to its index in the list)
    int kept = 0;
    for (int i = 0; i < scene_.ngeom; ++i) {
      const mjvGeom& geom = scene_.geoms[i];
      const bool drop = geom.objtype == mjOBJ_GEOM && geom.objid >= 0 &&
                        static_cast<size_t>(geom.objid) < hidden->size() && (*hidden)[static_cast<size_t>(geom.objid)];
      if (drop) continue;
      scene_.geoms[kept] = geom;
      if (scene_.geoms[kept].segid >= 0) scene_.geoms[kept].segid = kept;  // the colour MuJoCo draws is segid + 1
      ++kept;
    }
    scene_.ngeom = kept;
  }
  scene_.flags[mjRND_SEGMENT] = segmentation ? 1 : 0;
  scene_.flags[mjRND_IDCOLOR] = segmentation ? 1 : 0;
  const mjrRect viewport = {0, 0, width_, height_};
  // Other renderers on this thread (a video's) bind their own framebuffers: bind ours for every frame.
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  mjr_render(viewport, &scene_, &context_);
}

void OffscreenRenderer::RenderRaw(const mjData* data, int camera) {
  Draw(data, camera, false);
  mjr_readPixels(raw_rgb_.data(), raw_depth_.data(), mjrRect{0, 0, width_, height_}, &context_);
}

// mjr_readPixels' row 0 is the bottom row: both readers flip to row 0 at the top.
void OffscreenRenderer::ReadDepth(Frame* frame) const {
  frame->depth.resize(static_cast<size_t>(width_) * height_);
  const double zn = znear_, zf = zfar_;
  for (int row = 0; row < height_; ++row) {
    const size_t src = static_cast<size_t>(height_ - 1 - row) * width_, dst = static_cast<size_t>(row) * width_;
    for (int col = 0; col < width_; ++col) {
      const double d = raw_depth_[src + static_cast<size_t>(col)];
      frame->depth[dst + static_cast<size_t>(col)] = static_cast<float>(zn * zf / (zf - d * (zf - zn)));
    }
  }
}

void OffscreenRenderer::Render(const mjData* data, int camera, Frame* frame, bool with_segmentation) {
  const size_t pixels = static_cast<size_t>(width_) * height_;
  frame->width = width_;
  frame->height = height_;
  frame->rgb.resize(pixels * 3);
  // Colour and depth pass.
  RenderRaw(data, camera);
  for (int row = 0; row < height_; ++row) {
    const size_t src = static_cast<size_t>(height_ - 1 - row) * width_, dst = static_cast<size_t>(row) * width_;
    std::copy(raw_rgb_.begin() + static_cast<long>(src * 3), raw_rgb_.begin() + static_cast<long>((src + width_) * 3),
              frame->rgb.begin() + static_cast<long>(dst * 3));
  }
  ReadDepth(frame);
  frame->segmentation.clear();
  if (!with_segmentation) return;
  Draw(data, camera, true);
  mjr_readPixels(raw_rgb_.data(), nullptr, mjrRect{0, 0, width_, height_}, &context_);
  ReadSegmentation(frame);
}

void OffscreenRenderer::RenderPerception(const mjData* data, int camera, Frame* frame,
                                         const std::vector<uint8_t>* hidden) {
  RenderPerception(data, ModelCamera(camera), frame, hidden);
}

void OffscreenRenderer::RenderPerception(const mjData* data, const mjvCamera& camera, Frame* frame,
                                         const std::vector<uint8_t>* hidden) {
  frame->width = width_;
  frame->height = height_;
  frame->rgb.clear();
  Draw(data, camera, true, hidden);
  mjr_readPixels(raw_rgb_.data(), raw_depth_.data(), mjrRect{0, 0, width_, height_}, &context_);
  ReadDepth(frame);
  ReadSegmentation(frame);
}

void OffscreenRenderer::ReadSegmentation(Frame* frame) const {
  // Each geom drawn in a flat colour v + 1 encoding its segid, its index in the scene's geom list.
  frame->segmentation.assign(static_cast<size_t>(width_) * height_, -1);
  for (int row = 0; row < height_; ++row) {
    const size_t src = static_cast<size_t>(height_ - 1 - row) * width_, dst = static_cast<size_t>(row) * width_;
    for (int col = 0; col < width_; ++col) {
      const uint8_t* p = &raw_rgb_[(src + static_cast<size_t>(col)) * 3];
      const int value = p[0] | (p[1] << 8) | (p[2] << 16);
      if (value == 0 || value - 1 >= scene_.ngeom) continue;
      const mjvGeom& geom = scene_.geoms[value - 1];
      if (geom.objtype == mjOBJ_GEOM) frame->segmentation[dst + static_cast<size_t>(col)] = geom.objid;
    }
  }
}

}  // namespace rummage
