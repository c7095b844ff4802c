#include "benchmark/video/frame_canvas.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "env/mujoco/offscreen_renderer.h"

namespace rummage {

FrameCanvas::FrameCanvas(const mjModel* model, int width, int height)
    : width_(width), height_(height), model_(mj_copyModel(nullptr, model)) {
  // The copy's offscreen buffer is the video's size; everything else is the scene's model as it is.
  model_->vis.global.offwidth = width;
  model_->vis.global.offheight = height;
  mjv_defaultScene(&scene_);
  mjv_defaultOption(&option_);
  mjr_defaultContext(&context_);
  mjv_makeScene(model_.get(), &scene_, SceneCapacity(model_.get()));
  // Labels stay readable on large frames.
  try {
    mjr_makeContext(model_.get(), &context_, height >= 720 ? mjFONTSCALE_150 : mjFONTSCALE_100);
  } catch (...) {  // MuJoCo's errors throw (env/mujoco/physics_health.h)
    mjv_freeScene(&scene_);
    throw;
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN || context_.offWidth < width || context_.offHeight < height) {
    const std::string size = std::to_string(context_.offWidth) + "x" + std::to_string(context_.offHeight);
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    throw InputError("--video-width", "", "OpenGL gave an offscreen buffer of " + size + ", smaller than the frame");
  }
  pixels_.resize(static_cast<size_t>(width) * static_cast<size_t>(height) * 3);
}

FrameCanvas::~FrameCanvas() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

void FrameCanvas::DrawView(const mjData* data, const mjvCamera& camera, const mjrRect& rect) {
  mjvCamera view = camera;
  mjv_updateScene(model_.get(), const_cast<mjData*>(data), &option_, nullptr, &view, mjCAT_ALL, &scene_);
  RequireCompleteScene(scene_);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);  // a world's renderer on this thread binds its own between frames
  mjr_render(rect, &scene_, &context_);
}

void FrameCanvas::Rectangle(const mjrRect& rect, const Rgb& colour, float alpha) {
  if (rect.width <= 0 || rect.height <= 0) return;
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  mjr_rectangle(rect, colour.r, colour.g, colour.b, alpha);
}

void FrameCanvas::Text(const mjrRect& rect, int corner, const std::string& text, const std::string& text2, bool big) {
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  mjr_overlay(big ? mjFONT_BIG : mjFONT_NORMAL, corner, rect, text.c_str(), text2.empty() ? nullptr : text2.c_str(),
              &context_);
}

const std::vector<uint8_t>& FrameCanvas::Read() {
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  mjr_readPixels(pixels_.data(), nullptr, mjrRect{0, 0, width_, height_}, &context_);
  return pixels_;
}

mjvCamera OverviewCamera(const mjModel* model, const mjData* data, double aspect) {
  // The bounds of the cupboards (bodies named cupboard_*; every geom but the floor if there are none), boxes by
  // their half sizes (they stand axis-aligned), other shapes by their bounding spheres.
  const auto bounds = [&](bool cupboards_only, double* lo, double* hi) {
    bool any = false;
    for (int g = 0; g < model->ngeom; ++g) {
      if (model->geom_type[g] == mjGEOM_PLANE) continue;
      const char* body = mj_id2name(model, mjOBJ_BODY, model->geom_bodyid[g]);
      if (cupboards_only && (body == nullptr || std::string(body).rfind("cupboard_", 0) != 0)) continue;
      for (int a = 0; a < 3; ++a) {
        const double half = model->geom_type[g] == mjGEOM_BOX ? model->geom_size[3 * g + a] : model->geom_rbound[g];
        lo[a] = std::min(lo[a], data->geom_xpos[3 * g + a] - half);
        hi[a] = std::max(hi[a], data->geom_xpos[3 * g + a] + half);
      }
      any = true;
    }
    return any;
  };
  double lo[3] = {1e9, 1e9, 1e9}, hi[3] = {-1e9, -1e9, -1e9};
  mjvCamera camera;
  mjv_defaultFreeCamera(model, &camera);
  if (!bounds(true, lo, hi) && !bounds(false, lo, hi)) return camera;  // nothing but the floor
  const double t = std::tan(0.5 * model->vis.global.fovy * M_PI / 180.0);
  if (lo[0] < 0.0 && hi[0] > 0.0 && lo[1] < 0.0 && hi[1] > 0.0) {
    // Cupboards all round the robot (the ring layout): from above and behind its south-west, looking at the middle,
    // so the openings of N and E and the robot between them are in view.
    camera.lookat[0] = camera.lookat[1] = 0.0;
    camera.lookat[2] = 0.5 * (lo[2] + hi[2]);
    camera.azimuth = 60.0;
    camera.elevation = -60.0;
    camera.distance = 1.25 * std::max(hi[0] - lo[0], hi[1] - lo[1]) / (2.0 * t * std::min(1.0, aspect));
    return camera;
  }
  // Looking along +y at the openings' plane, from above the robot's head, the whole row in view.
  camera.lookat[0] = 0.5 * (lo[0] + hi[0]);
  camera.lookat[1] = lo[1];
  camera.lookat[2] = 0.5 * (lo[2] + hi[2]);
  camera.azimuth = 90.0;
  camera.elevation = -20.0;
  camera.distance = 1.1 * std::max(0.5 * (hi[0] - lo[0]) / (aspect * t), 0.5 * (hi[2] - lo[2]) / t);
  return camera;
}

mjvCamera FixedCamera(int id) {
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  camera.type = mjCAMERA_FIXED;
  camera.fixedcamid = id;
  return camera;
}

}  // namespace rummage
