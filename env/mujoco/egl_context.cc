#include "env/mujoco/egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>

#include <cstdlib>
#include <vector>

#include "core/error.h"

namespace rummage {
namespace {

EGLDisplay OpenDisplay(const std::string& platform, std::string* why) {
  const auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display == nullptr) {
    *why = "eglGetPlatformDisplayEXT is not available";
    return EGL_NO_DISPLAY;
  }
  if (platform == "surfaceless") {
    return get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  }
  // Device platform: the first device that initialises.
  const auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  if (query_devices == nullptr) {
    *why = "eglQueryDevicesEXT is not available";
    return EGL_NO_DISPLAY;
  }
  EGLint count = 0;
  query_devices(0, nullptr, &count);
  std::vector<EGLDeviceEXT> devices(static_cast<size_t>(std::max(count, 0)));
  if (count <= 0 || !query_devices(count, devices.data(), &count)) {
    *why = "no EGL devices";
    return EGL_NO_DISPLAY;
  }
  return get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[0], nullptr);
}

}  // namespace

std::unique_ptr<EglContext> EglContext::Create() {
  std::vector<std::string> platforms = {"surfaceless", "device"};
  if (const char* chosen = std::getenv("RUMMAGE_EGL_PLATFORM"); chosen != nullptr && *chosen != '\0') {
    if (std::string(chosen) != "surfaceless" && std::string(chosen) != "device") {
      throw InputError("EGL", "RUMMAGE_EGL_PLATFORM", std::string("unknown platform '") + chosen +
                                                          "' (expected surfaceless or device)");
    }
    platforms = {chosen};
  }
  std::string failures;
  for (const std::string& platform : platforms) {
    std::string why;
    EGLDisplay display = OpenDisplay(platform, &why);
    EGLint major = 0, minor = 0;
    if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor)) {
      failures += (failures.empty() ? "" : "; ") + platform + ": " + (why.empty() ? "cannot initialise display" : why);
      continue;
    }
    const EGLint attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8,
                                 EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, 24,
                                 EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config;
    EGLint configs = 0;
    if (!eglChooseConfig(display, attributes, &config, 1, &configs) || configs < 1 || !eglBindAPI(EGL_OPENGL_API)) {
      eglTerminate(display);
      failures += (failures.empty() ? "" : "; ") + platform + ": no OpenGL pbuffer config";
      continue;
    }
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
    if (context == EGL_NO_CONTEXT || !eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
      if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
      eglTerminate(display);
      failures += (failures.empty() ? "" : "; ") + platform + ": cannot make a context current";
      continue;
    }
    std::unique_ptr<EglContext> result(new EglContext());
    result->display_ = display;
    result->context_ = context;
    result->platform_ = platform;
    const GLubyte* renderer = glGetString(GL_RENDERER);
    result->renderer_ = renderer ? reinterpret_cast<const char*>(renderer) : "unknown";
    return result;
  }
  throw InputError("EGL", "display", "no headless OpenGL context could be made (" + failures +
                                         "); install libegl-mesa0 and libgl1-mesa-dri (scripts/install-deps.sh)");
}

EglContext::~EglContext() {
  if (display_ != nullptr) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != nullptr) eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
}

void EglContext::MakeCurrent() const {
  if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
    throw InputError("EGL", platform_, "cannot make the context current again");
  }
}

void EnsureThreadEglContext() {
  if (eglGetCurrentContext() != EGL_NO_CONTEXT) return;
  // Made once per thread and kept: renderers made under it may still be alive, so it is made current again, never
  // replaced.
  thread_local std::unique_ptr<EglContext> context;
  if (context) {
    context->MakeCurrent();
  } else {
    context = EglContext::Create();
  }
}

}  // namespace rummage
