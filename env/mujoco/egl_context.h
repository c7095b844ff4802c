// A headless OpenGL context through EGL, current on the calling thread, for MuJoCo's offscreen renderer.
// No X server. With a hardware EGL device (a GPU), the EGL device platform on the device egl_device.h chooses
// (RUMMAGE_EGL_DEVICE, CUDA_VISIBLE_DEVICES, SLURM_JOB_GPUS, else the first); without one, Mesa's surfaceless
// platform (llvmpipe on CPU-only machines). Each is the other's fallback. RUMMAGE_EGL_PLATFORM=surfaceless|device
// allows only that one.
#pragma once

#include <nlohmann/json.hpp>

#include <memory>
#include <string>

#include "env/world_registry.h"  // RenderingInfo

namespace rummage {


class EglContext {
 public:
  // Throws InputError("EGL", platform, ...) with the reason when no display or context can be made.
  static std::unique_ptr<EglContext> Create();
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  void MakeCurrent() const;  // on the calling thread; throws InputError if EGL refuses
  const RenderingInfo& info() const { return info_; }
  const std::string& platform() const { return info_.platform; }
  const std::string& renderer() const { return info_.renderer; }

 private:
  friend RenderingInfo ThreadRenderingInfo();
  EglContext() = default;
  void* display_ = nullptr;
  void* context_ = nullptr;
  RenderingInfo info_;
};

// Makes sure an OpenGL context is current on this thread: the current one if there is one (e.g. a caller's own
// EglContext), otherwise a context made on first use and kept for the thread's life (contexts are slow to make,
// and MuJoCo's renderers on a thread share it).
void EnsureThreadEglContext();
// What renders on this thread (making its context if there is none yet).
RenderingInfo ThreadRenderingInfo();

}  // namespace rummage
