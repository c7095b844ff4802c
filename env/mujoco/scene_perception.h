// What the MuJoCo world's looks perceive: the robot posed to look into a container (RobotRig), the perception pass
// rendered, objects detected from segmentation (at least min_pixels over all their geoms, seen through their own
// cupboard's opening), and the depth image as a point cloud in the container's frame with the camera as ray origin.
//
// The noisy detector (miss_rate, confusion_rate; env/noisy_detector.h) is seeded by Reset.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/random.h"
#include "env/mujoco/mujoco_world_options.h"
#include "env/mujoco/offscreen_renderer.h"
#include "env/mujoco/robot_rig.h"
#include "env/noisy_detector.h"
#include "env/mujoco/scene_physics.h"
#include "env/world.h"

namespace rummage {

class ScenePerception {
 public:
  // An EglContext must be current on the calling thread. physics and rig must outlive this.
  ScenePerception(ScenePhysics& physics, RobotRig& rig, const MujocoWorldOptions& options, int num_types);

  void Reset(uint64_t seed) { detector_.Reset(seed, physics_.domain().objects.size()); }
  // Renders container c as a look does and returns the objects in view (true ids, no detector noise), changing
  // nothing but the robot's pose and the last frame.
  std::vector<int> ObjectsInView(int c);
  // The same with the objects `removed` left out of the scene as well (and of the answer).
  std::vector<int> ObjectsInViewWithout(int c, const std::vector<int>& removed);
  // A look into c: the objects in view that are not yet `seen` and that the detector does not miss (by their
  // current box and reported type), and the point cloud; info gets visible_objects and missed_detections.
  Observation Look(int c, const std::vector<bool>& seen, StepInfo* info);
  // The geoms a look into container c leaves out of its perception pass: objects apart from c
  // (ScenePhysics::ApartFrom). None of them can stand between the camera and c's interior.
  std::vector<uint8_t> GeomsHiddenFromLook(int c) const;
  const Frame& last_frame() const { return frame_; }  // depth and segmentation of the last look; no colour
  // The same camera and pose as the last look (or the scene's first camera), colour with every effect on.
  Frame RenderPicture();

 private:
  ScenePhysics& physics_;
  RobotRig& rig_;
  int width_, height_, min_pixels_, cloud_stride_;
  double max_range_;
  NoisyDetector detector_;
  std::unique_ptr<OffscreenRenderer> renderer_;           // perception (OffscreenRenderer::Buffers::kPerception)
  std::unique_ptr<OffscreenRenderer> picture_renderer_;  // as the model says (multisampled), made on first use
  Frame frame_;
};

}  // namespace rummage
