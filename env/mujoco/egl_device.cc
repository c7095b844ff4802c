#include "env/mujoco/egl_device.h"

#include <algorithm>
#include <cctype>

#include "core/error.h"

namespace rummage {
namespace {

// A non-negative decimal integer of at most 6 digits, or -1.
int Index(const std::string& text) {
  if (text.empty() || text.size() > 6) return -1;
  for (const char c : text) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return -1;
  }
  return std::stoi(text);
}

std::string FirstEntry(const std::string& list) {
  std::string first = list.substr(0, list.find(','));
  first.erase(std::remove_if(first.begin(), first.end(), [](unsigned char c) { return std::isspace(c); }), first.end());
  return first;
}

}  // namespace

EglDeviceChoice ChooseEglDevice(const std::vector<EglDeviceInfo>& devices, const EnvironmentLookup& environment) {
  const auto get = [&](const char* name) {
    const char* value = environment ? environment(name) : nullptr;
    return value != nullptr ? std::string(value) : std::string();
  };
  if (const std::string chosen = get("RUMMAGE_EGL_DEVICE"); !chosen.empty()) {
    const int index = Index(chosen);
    if (index < 0 || index >= static_cast<int>(devices.size())) {
      const std::string range =
          devices.empty() ? "EGL lists no devices here" : "EGL lists " + std::to_string(devices.size()) +
                                                              " device(s), 0 to " + std::to_string(devices.size() - 1);
      throw InputError("EGL", "RUMMAGE_EGL_DEVICE", "'" + chosen + "' is not a device index: " + range);
    }
    return {index, "RUMMAGE_EGL_DEVICE=" + chosen + (devices[static_cast<size_t>(index)].software ? " (software)" : "")};
  }
  std::vector<int> hardware;
  for (size_t i = 0; i < devices.size(); ++i) {
    if (!devices[i].software) hardware.push_back(static_cast<int>(i));
  }
  if (hardware.empty()) return {-1, "no hardware EGL device"};
  for (const char* variable : {"CUDA_VISIBLE_DEVICES", "SLURM_JOB_GPUS"}) {
    const std::string value = get(variable);
    if (value.empty()) continue;
    const std::string first = FirstEntry(value);
    const int index = Index(first);
    const std::string named = std::string(variable) + "=" + value;
    if (index >= 0 && index < static_cast<int>(hardware.size())) {
      return {hardware[static_cast<size_t>(index)], named + ": hardware device " + first};
    }
    const std::string why = index < 0 ? "not an index" : "EGL lists " + std::to_string(hardware.size()) +
                                                             " hardware device(s) (the others hidden from the job)";
    return {hardware.front(), named + " (" + why + "): the first hardware device"};
  }
  return {hardware.front(), "the first hardware device"};
}

bool IsSoftwareRenderer(const std::string& gl_renderer) {
  std::string lower = gl_renderer;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char* name : {"llvmpipe", "softpipe", "swrast", "software rasterizer", "swiftshader"}) {
    if (lower.find(name) != std::string::npos) return true;
  }
  return false;
}

}  // namespace rummage
