#include "env/mujoco/scene_perception.h"

#include <algorithm>

#include "env/mujoco/perception.h"

namespace rummage {

ScenePerception::ScenePerception(ScenePhysics& physics, RobotRig& rig, const MujocoWorldOptions& options,
                                 int num_types)
    : physics_(physics),
      rig_(rig),
      width_(options.width),
      height_(options.height),
      min_pixels_(options.min_pixels),
      cloud_stride_(options.cloud_stride),
      max_range_(options.max_range),
      detector_(options.miss_rate, options.confusion_rate, num_types),
      renderer_(std::make_unique<OffscreenRenderer>(physics.model(), options.width, options.height,
                                                    OffscreenRenderer::Buffers::kPerception)) {}

std::vector<uint8_t> ScenePerception::GeomsHiddenFromLook(int c) const {
  const size_t n = physics_.domain().objects.size();
  std::vector<uint8_t> away(n, 0);  // by object
  for (size_t o = 0; o < n; ++o) away[o] = physics_.ApartFrom(static_cast<int>(o), c);
  std::vector<uint8_t> hidden(static_cast<size_t>(physics_.model()->ngeom), 0);
  for (size_t g = 0; g < hidden.size(); ++g) {
    const int object = physics_.ObjectOfGeom(static_cast<int>(g));
    hidden[g] = object >= 0 && away[static_cast<size_t>(object)];
  }
  return hidden;
}

Frame ScenePerception::RenderPicture() {
  if (!picture_renderer_) picture_renderer_ = std::make_unique<OffscreenRenderer>(physics_.model(), width_, height_);
  Frame picture;
  picture_renderer_->Render(physics_.data(), rig_.PictureCamera(), &picture);
  return picture;
}

std::vector<int> ScenePerception::ObjectsInView(int c) { return ObjectsInViewWithout(c, {}); }

std::vector<int> ScenePerception::ObjectsInViewWithout(int c, const std::vector<int>& removed) {
  const int camera = rig_.PoseToLookAt(c);
  std::vector<uint8_t> hidden = GeomsHiddenFromLook(c);
  std::vector<uint8_t> gone(physics_.domain().objects.size(), 0);  // by object
  for (int o : removed) gone[static_cast<size_t>(o)] = 1;
  for (size_t g = 0; g < hidden.size(); ++g) {
    const int object = physics_.ObjectOfGeom(static_cast<int>(g));
    if (object >= 0 && gone[static_cast<size_t>(object)]) hidden[g] = 1;
  }
  renderer_->RenderPerception(physics_.data(), camera, &frame_, &hidden);
  const Domain& domain = physics_.domain();
  std::vector<int> pixels(domain.objects.size(), 0);  // over all of an object's geoms
  for (const GeomDetection& d : DetectGeoms(frame_, 1)) {
    const int object = physics_.ObjectOfGeom(d.geom);
    if (object >= 0) pixels[static_cast<size_t>(object)] += d.pixels;
  }
  std::vector<int> visible;
  for (size_t object = 0; object < pixels.size(); ++object) {
    // Seen through the opening of its own cupboard only.
    if (pixels[object] >= min_pixels_ && domain.objects[object].container == c &&
        !physics_.IsRemoved(static_cast<int>(object)) && !gone[object]) {
      visible.push_back(static_cast<int>(object));
    }
  }
  return visible;
}

Observation ScenePerception::Look(int c, const std::vector<bool>& seen, StepInfo* info) {
  const std::vector<int> visible = ObjectsInView(c);
  const int camera = rig_.PictureCamera();
  Observation observation;
  observation.posed_boxes = true;
  int missed = 0;
  for (int object : visible) {  // in id order, so the detector's draws are deterministic
    if (seen[static_cast<size_t>(object)]) continue;
    if (detector_.Misses()) {
      ++missed;
      continue;
    }
    const int type = physics_.domain().objects[static_cast<size_t>(object)].type;
    observation.objects.push_back({object, detector_.ReportedType(object, type), c, physics_.CurrentBox(object)});
  }
  info->visible_objects = static_cast<int>(visible.size());
  info->missed_detections = missed;
  PointCloudSighting cloud;
  cloud.container = c;
  const ContainerFrame& frame = physics_.frame(c);
  cloud.points = DepthToWorldPoints(frame_, physics_.model(), physics_.data(), camera, cloud_stride_);
  for (Eigen::Vector3d& p : cloud.points) p = frame.ToLocal(p);
  cloud.origin = frame.ToLocal(CameraPosition(physics_.data(), camera));
  // Rays need to reach only the back of this cupboard: beyond it they would cost octree updates for nothing.
  const auto& in = physics_.domain().containers[static_cast<size_t>(c)].interior;
  double reach = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d p((corner & 1) * in[0], ((corner >> 1) & 1) * in[1], ((corner >> 2) & 1) * in[2]);
    reach = std::max(reach, (p - cloud.origin).norm());
  }
  cloud.max_range = std::min(max_range_, reach + 0.05);
  observation.clouds.push_back(std::move(cloud));
  return observation;
}

}  // namespace rummage

