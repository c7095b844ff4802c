// A headless OpenGL context through EGL, current on the calling thread, for MuJoCo's offscreen renderer.
// No X server: the Mesa surfaceless platform works on CPU-only machines (llvmpipe); the EGL device platform is
// the usual route on GPU machines. RUMMAGE_EGL_PLATFORM=surfaceless|device picks one; by default surfaceless is
// tried first, then device.
#pragma once

#include <memory>
#include <string>

namespace rummage {

class EglContext {
 public:
  // Throws InputError("EGL", platform, ...) with the reason when no display or context can be made.
  static std::unique_ptr<EglContext> Create();
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  void MakeCurrent() const;  // on the calling thread; throws InputError if EGL refuses
  const std::string& platform() const { return platform_; }
  const std::string& renderer() const { return renderer_; }  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

 private:
  EglContext() = default;
  void* display_ = nullptr;
  void* context_ = nullptr;
  std::string platform_, renderer_;
};

// Makes sure an OpenGL context is current on this thread: the current one if there is one (e.g. a caller's own
// EglContext), otherwise a context made on first use and kept for the thread's life (contexts are slow to make,
// and MuJoCo's renderers on a thread share it).
void EnsureThreadEglContext();

}  // namespace rummage
