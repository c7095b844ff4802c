// Which EGL device renders, chosen from the device list and the environment. Kept apart from EGL itself so that
// the choice can be tested on made-up device lists (tests/env/mujoco/egl_device_test.cc).
//
// 1. RUMMAGE_EGL_DEVICE=N: device N of EGL's list, hardware or not (an index that does not exist is an error).
// 2. Otherwise the first entry of CUDA_VISIBLE_DEVICES, else of SLURM_JOB_GPUS (what a scheduler gave the job),
//    as an index among the hardware devices. Where it cannot be one (a GPU UUID, or more GPUs named than EGL
//    lists, as when cgroups hide the others), the first hardware device, and the reason says so.
// 3. Otherwise the first hardware device.
// No hardware device (a CPU-only machine): none, and Mesa's surfaceless platform renders in software.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace rummage {

struct EglDeviceInfo {
  bool software = false;  // Mesa's software device (EGL_MESA_device_software)
  std::string drm_file;   // its DRM device file (EGL_EXT_device_drm), e.g. /dev/dri/renderD128; empty if none
};

struct EglDeviceChoice {
  int device = -1;     // index into the device list; -1: no hardware device
  std::string reason;  // why, for logs and context.json, e.g. "CUDA_VISIBLE_DEVICES=1: hardware device 1"
};

// The environment as a lookup (std::getenv in the program, a map in tests); returns null for unset.
using EnvironmentLookup = std::function<const char*(const char*)>;

// Throws InputError("EGL", "RUMMAGE_EGL_DEVICE", ...) for an index that is not a device.
EglDeviceChoice ChooseEglDevice(const std::vector<EglDeviceInfo>& devices, const EnvironmentLookup& environment);

// Whether a GL_RENDERER string names a software rasteriser (llvmpipe, softpipe, swrast, ...).
bool IsSoftwareRenderer(const std::string& gl_renderer);

}  // namespace rummage
