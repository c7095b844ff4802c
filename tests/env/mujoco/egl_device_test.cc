// Which EGL device renders, on made-up device lists and environments (this machine has no GPU), and what the
// context made here reports.
#include "env/mujoco/egl_device.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "tests/test_helpers.h"

namespace rummage {
namespace {

EnvironmentLookup Environment(std::map<std::string, std::string> values) {
  return [values = std::move(values)](const char* name) -> const char* {
    const auto it = values.find(name);
    return it == values.end() ? nullptr : it->second.c_str();
  };
}

const EglDeviceInfo kSoftware{true, ""};
EglDeviceInfo Gpu(int n) { return {false, "/dev/dri/renderD" + std::to_string(128 + n)}; }

TEST(EglDeviceTest, NoHardwareDeviceMeansSoftwareRendering) {
  EXPECT_EQ(ChooseEglDevice({}, Environment({})).device, -1);
  EXPECT_EQ(ChooseEglDevice({kSoftware}, Environment({})).device, -1);
  // A scheduler's GPU variables change nothing without a hardware device.
  EXPECT_EQ(ChooseEglDevice({kSoftware}, Environment({{"CUDA_VISIBLE_DEVICES", "0"}})).device, -1);
}

TEST(EglDeviceTest, TheFirstHardwareDeviceIsPreferredOverSoftware) {
  // NVIDIA lists its GPUs, Mesa adds its software device, in any order.
  const EglDeviceChoice choice = ChooseEglDevice({kSoftware, Gpu(0), Gpu(1)}, Environment({}));
  EXPECT_EQ(choice.device, 1);
  EXPECT_EQ(choice.reason, "the first hardware device");
}

TEST(EglDeviceTest, RummageEglDeviceWinsAndMustExist) {
  const std::vector<EglDeviceInfo> devices = {Gpu(0), Gpu(1), kSoftware};
  EXPECT_EQ(ChooseEglDevice(devices, Environment({{"RUMMAGE_EGL_DEVICE", "1"}, {"CUDA_VISIBLE_DEVICES", "0"}})).device, 1);
  // Asked for by name, even the software device.
  const EglDeviceChoice software = ChooseEglDevice(devices, Environment({{"RUMMAGE_EGL_DEVICE", "2"}}));
  EXPECT_EQ(software.device, 2);
  EXPECT_NE(software.reason.find("software"), std::string::npos) << software.reason;
  for (const char* bad : {"3", "-1", "gpu", "1.5", "9999999"}) {
    testing::ExpectInputError([&] { ChooseEglDevice(devices, Environment({{"RUMMAGE_EGL_DEVICE", bad}})); },
                              {"EGL", "RUMMAGE_EGL_DEVICE", std::string("'") + bad + "'", "3 device(s)"});
  }
  testing::ExpectInputError([&] { ChooseEglDevice({}, Environment({{"RUMMAGE_EGL_DEVICE", "0"}})); },
                            {"RUMMAGE_EGL_DEVICE", "EGL lists no devices here"});
}

TEST(EglDeviceTest, TheSchedulersGpuPicksTheHardwareDevice) {
  const std::vector<EglDeviceInfo> devices = {Gpu(0), kSoftware, Gpu(1), Gpu(2)};  // hardware: 0, 2, 3
  EXPECT_EQ(ChooseEglDevice(devices, Environment({{"CUDA_VISIBLE_DEVICES", "2,3"}})).device, 3);
  EXPECT_EQ(ChooseEglDevice(devices, Environment({{"CUDA_VISIBLE_DEVICES", " 1 "}})).device, 2);
  EXPECT_EQ(ChooseEglDevice(devices, Environment({{"SLURM_JOB_GPUS", "1"}})).device, 2);
  // CUDA_VISIBLE_DEVICES before SLURM_JOB_GPUS.
  EXPECT_EQ(ChooseEglDevice(devices, Environment({{"CUDA_VISIBLE_DEVICES", "0"}, {"SLURM_JOB_GPUS", "2"}})).device, 0);
  const EglDeviceChoice named = ChooseEglDevice(devices, Environment({{"SLURM_JOB_GPUS", "2"}}));
  EXPECT_EQ(named.reason, "SLURM_JOB_GPUS=2: hardware device 2");
}

TEST(EglDeviceTest, GpusThatCannotBeMappedFallBackToTheFirstHardwareDeviceAndSaySo) {
  const std::vector<EglDeviceInfo> one = {Gpu(0), kSoftware};
  // cgroups show the job only its GPU, while the scheduler names it by its number on the node.
  const EglDeviceChoice hidden = ChooseEglDevice(one, Environment({{"SLURM_JOB_GPUS", "5"}}));
  EXPECT_EQ(hidden.device, 0);
  EXPECT_NE(hidden.reason.find("1 hardware device(s)"), std::string::npos) << hidden.reason;
  const EglDeviceChoice uuid =
      ChooseEglDevice(one, Environment({{"CUDA_VISIBLE_DEVICES", "GPU-8f3a1c2e-0000-1111-2222-333344445555"}}));
  EXPECT_EQ(uuid.device, 0);
  EXPECT_NE(uuid.reason.find("not an index"), std::string::npos) << uuid.reason;
  // An empty variable is as good as unset.
  EXPECT_EQ(ChooseEglDevice(one, Environment({{"CUDA_VISIBLE_DEVICES", ""}})).reason, "the first hardware device");
}

TEST(EglDeviceTest, SoftwareRenderersAreRecognised) {
  EXPECT_TRUE(IsSoftwareRenderer("llvmpipe (LLVM 15.0.6, 256 bits)"));
  EXPECT_TRUE(IsSoftwareRenderer("softpipe"));
  EXPECT_TRUE(IsSoftwareRenderer("Mesa X11 swrast"));
  EXPECT_FALSE(IsSoftwareRenderer("NVIDIA A100-SXM4-40GB/PCIe/SSE2"));
  EXPECT_FALSE(IsSoftwareRenderer("AMD Radeon RX 6800 (navi21, LLVM 15.0.6, DRM 3.49, 6.1.0-18-amd64)"));
}

}  // namespace
}  // namespace rummage
