#include "env/mujoco/egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>

#include <cstdlib>
#include <vector>

#include "core/error.h"
#include "env/mujoco/egl_device.h"

namespace rummage {
namespace {

template <typename Function>
Function Extension(const char* name) {
  return reinterpret_cast<Function>(eglGetProcAddress(name));
}

// The EGL devices (eglQueryDevicesEXT) and what each is; empty where EGL cannot list devices.
std::vector<EGLDeviceEXT> QueryDevices(std::vector<EglDeviceInfo>* infos) {
  const auto query_devices = Extension<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  const auto query_string = Extension<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
  EGLint count = 0;
  if (query_devices == nullptr || !query_devices(0, nullptr, &count) || count <= 0) return {};
  std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count));
  if (!query_devices(count, devices.data(), &count)) return {};
  devices.resize(static_cast<size_t>(std::max(count, 0)));
  for (EGLDeviceEXT device : devices) {
    EglDeviceInfo info;
    const char* extensions = query_string ? query_string(device, EGL_EXTENSIONS) : nullptr;
    const std::string list = extensions ? extensions : "";
    info.software = list.find("EGL_MESA_device_software") != std::string::npos;
    if (list.find("EGL_EXT_device_drm") != std::string::npos && query_string) {
      const char* file = query_string(device, EGL_DRM_DEVICE_FILE_EXT);
      info.drm_file = file ? file : "";
    }
    infos->push_back(info);
  }
  return devices;
}

EGLDisplay OpenDisplay(const std::string& platform, EGLDeviceEXT device, std::string* why) {
  const auto get_platform_display = Extension<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  if (get_platform_display == nullptr) {
    *why = "eglGetPlatformDisplayEXT is not available";
    return EGL_NO_DISPLAY;
  }
  if (platform == "surfaceless") return get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (device == nullptr) {
    *why = "no EGL devices";
    return EGL_NO_DISPLAY;
  }
  return get_platform_display(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
}

std::string GlString(GLenum name) {
  const GLubyte* text = glGetString(name);
  return text ? reinterpret_cast<const char*>(text) : "unknown";
}

}  // namespace

std::unique_ptr<EglContext> EglContext::Create() {
  std::vector<EglDeviceInfo> infos;
  const std::vector<EGLDeviceEXT> devices = QueryDevices(&infos);
  const EglDeviceChoice choice = ChooseEglDevice(infos, [](const char* name) { return std::getenv(name); });
  // A hardware device first when there is one (surfaceless Mesa would render on the CPU even on a GPU node).
  std::vector<std::string> platforms =
      choice.device >= 0 ? std::vector<std::string>{"device", "surfaceless"} : std::vector<std::string>{"surfaceless", "device"};
  if (const char* chosen = std::getenv("RUMMAGE_EGL_PLATFORM"); chosen != nullptr && *chosen != '\0') {
    if (std::string(chosen) != "surfaceless" && std::string(chosen) != "device") {
      throw InputError("EGL", "RUMMAGE_EGL_PLATFORM", std::string("unknown platform '") + chosen +
                                                          "' (expected surfaceless or device)");
    }
    platforms = {chosen};
  }
  const int device_index = choice.device >= 0 ? choice.device : devices.empty() ? -1 : 0;
  std::string failures;
  for (const std::string& platform : platforms) {
    std::string why;
    const bool on_device = platform == "device";
    EGLDisplay display =
        OpenDisplay(platform, on_device && device_index >= 0 ? devices[static_cast<size_t>(device_index)] : nullptr, &why);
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
    RenderingInfo& info = result->info_;
    info.platform = platform;
    info.device = on_device ? device_index : -1;
    info.selection = on_device ? choice.reason : choice.reason + "; Mesa surfaceless";
    if (!failures.empty()) info.selection += " (after " + failures + ")";  // e.g. the chosen device would not open
    info.vendor = GlString(GL_VENDOR);
    info.renderer = GlString(GL_RENDERER);
    info.software = IsSoftwareRenderer(info.renderer) ||
                    (on_device && device_index >= 0 && infos[static_cast<size_t>(device_index)].software);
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
    throw InputError("EGL", info_.platform, "cannot make the context current again");
  }
}

namespace {
// Made once per thread and kept: renderers made under it may still be alive, so it is made current again, never
// replaced.
thread_local std::unique_ptr<EglContext> thread_context;
}  // namespace

void EnsureThreadEglContext() {
  if (eglGetCurrentContext() != EGL_NO_CONTEXT) return;
  if (thread_context) {
    thread_context->MakeCurrent();
  } else {
    thread_context = EglContext::Create();
  }
}

RenderingInfo ThreadRenderingInfo() {
  EnsureThreadEglContext();
  if (thread_context && eglGetCurrentContext() == thread_context->context_) return thread_context->info();
  RenderingInfo info;  // a context the caller made
  info.platform = "caller's context";
  info.selection = "made by the caller";
  info.vendor = GlString(GL_VENDOR);
  info.renderer = GlString(GL_RENDERER);
  info.software = IsSoftwareRenderer(info.renderer);
  return info;
}

}  // namespace rummage
