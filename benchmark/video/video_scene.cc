#include "benchmark/video/video_scene.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

#include "env/mujoco/scene_mjcf.h"

namespace rummage {

KinematicReplayScene::KinematicReplayScene(const Domain& domain, const ObjectLibrary& objects, int width, int height)
    : domain_(domain), layout_(LayoutScene(domain)) {
  SceneOptions options;
  options.offscreen_width = width;
  options.offscreen_height = height;
  model_ = LoadMjcfString(DomainToMjcf(domain, objects, options), "replay scene");
  data_.reset(mj_makeData(model_.get()));
  for (size_t i = 0; i < domain.objects.size(); ++i) {
    const int body = mj_name2id(model_.get(), mjOBJ_BODY, ("object_" + std::to_string(i)).c_str());
    qpos_of_object_.push_back(model_->jnt_qposadr[model_->body_jntadr[body]]);
  }
  mj_forward(model_.get(), data_.get());
}

namespace {

Eigen::Vector3d At(const double* xyz) { return Eigen::Vector3d(xyz[0], xyz[1], xyz[2]); }

RemovalFocus FocusIn(const Domain& domain, const mjData* data, int object_body, const ContainerFrame& frame,
                     int container) {
  RemovalFocus focus;
  focus.object = At(data->xpos + 3 * object_body);
  focus.frame = frame;
  const std::array<double, 3>& interior = domain.containers[static_cast<size_t>(container)].interior;
  focus.interior = Eigen::Vector3d(interior[0], interior[1], interior[2]);
  const Eigen::Vector3d local = frame.ToLocal(focus.object);
  focus.object_inside = (local.array() >= 0.0).all() && (local.array() <= focus.interior.array()).all();
  return focus;
}

}  // namespace

std::optional<RemovalFocus> MujocoWorldScene::FocusOn(int object) const {
  const int c = world_.domain().objects[static_cast<size_t>(object)].container;
  RemovalFocus focus = FocusIn(world_.domain(), world_.data(), world_.ObjectBody(object), world_.container_frame(c), c);
  if (const int hand = world_.MovingHandBody(); hand >= 0) focus.hand = At(world_.data()->xpos + 3 * hand);
  if (const int eye = world_.HeadCamera(); eye >= 0) focus.eye = At(world_.data()->cam_xpos + 3 * eye);
  return focus;
}

std::optional<RemovalFocus> KinematicReplayScene::FocusOn(int object) const {
  const int c = domain_.objects[static_cast<size_t>(object)].container;
  const int body = mj_name2id(model_.get(), mjOBJ_BODY, ("object_" + std::to_string(object)).c_str());
  return FocusIn(domain_, data_.get(), body, layout_.frames[static_cast<size_t>(c)], c);
}

int KinematicReplayScene::ViewCamera(int container) const {
  return mj_name2id(model_.get(), mjOBJ_CAMERA, ("look_" + std::to_string(container)).c_str());
}

void KinematicReplayScene::Replay(const Action& action, const StepResult& result, double frame_dt,
                                  const std::function<void(double)>& advance) {
  if (action.kind != Action::Kind::kRemove || !result.ok) return;
  const DomainObject& object = domain_.objects[static_cast<size_t>(action.object)];
  double* q = data_->qpos + qpos_of_object_[static_cast<size_t>(action.object)];
  const ContainerFrame& frame = layout_.frames[static_cast<size_t>(object.container)];
  const double depth = object.box.max[1] - object.box.min[1];
  const double headroom =
      domain_.containers[static_cast<size_t>(object.container)].interior[2] - object.box.max[2];
  const Eigen::Vector3d p0(q[0], q[1], q[2]);
  const auto [start, p1, p2] = ScriptedRemovalPath(p0, headroom, depth, frame);  // the MuJoCo world's path
  const auto show = [&](const Eigen::Vector3d& p) {
    for (int a = 0; a < 3; ++a) q[a] = p[a];
    mj_kinematics(model_.get(), data_.get());
    mj_camlight(model_.get(), data_.get());
  };
  for (const auto& [from, to, speed] : {std::tuple{p0, p1, kScriptedLiftSpeed}, std::tuple{p1, p2, kScriptedSlideSpeed}}) {
    const int frames = std::max(1, static_cast<int>(std::ceil((to - from).norm() / speed / frame_dt)));
    for (int k = 1; k <= frames; ++k) {
      show(from + (to - from) * (static_cast<double>(k) / frames));
      data_->time += frame_dt;
      advance(frame_dt);
    }
  }
  const Eigen::Vector3d slot = SideTableSlot(removed_++);
  show(Eigen::Vector3d(slot.x(), slot.y(), slot.z() + (p0.z() - frame.origin.z())));  // as high above the table as it stood
}

std::unique_ptr<VideoScene> SceneToFilm(World& world, const Domain& domain, const ObjectLibrary* objects, int width,
                                        int height) {
  if (const auto* simulated = dynamic_cast<const MujocoWorld*>(&world)) {
    return std::make_unique<MujocoWorldScene>(*simulated);
  }
  if (objects == nullptr) throw std::logic_error("a replayed world needs its catalog's object library");
  return std::make_unique<KinematicReplayScene>(domain, *objects, width, height);
}

}  // namespace rummage
