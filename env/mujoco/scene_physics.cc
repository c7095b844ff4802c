#include "env/mujoco/scene_physics.h"

#include <algorithm>
#include <string>

namespace rummage {

ScenePhysics::ScenePhysics(const DomainWorld& world, const SceneLayout& layout, MjModelPtr model, bool simulate)
    : world_(world), layout_(layout), simulate_(simulate), model_(std::move(model)) {
  data_.reset(mj_makeData(model_.get()));
  const Domain& domain = world_.domain();
  object_of_geom_.assign(static_cast<size_t>(model_->ngeom), -1);
  std::vector<int> object_of_body(static_cast<size_t>(model_->nbody), -1);
  for (size_t i = 0; i < domain.objects.size(); ++i) {
    const int body = mj_name2id(model_.get(), mjOBJ_BODY, ("object_" + std::to_string(i)).c_str());
    object_of_body[static_cast<size_t>(body)] = static_cast<int>(i);
    body_of_object_.push_back(body);
    qpos_of_object_.push_back(model_->jnt_qposadr[model_->body_jntadr[body]]);
    dof_of_object_.push_back(model_->jnt_dofadr[model_->body_jntadr[body]]);
  }
  for (int g = 0; g < model_->ngeom; ++g) {
    object_of_geom_[static_cast<size_t>(g)] = object_of_body[static_cast<size_t>(model_->geom_bodyid[g])];
  }
  contype_.assign(model_->geom_contype, model_->geom_contype + model_->ngeom);
  conaffinity_.assign(model_->geom_conaffinity, model_->geom_conaffinity + model_->ngeom);
}

void ScenePhysics::Reset() {
  mj_resetData(model_.get(), data_.get());
  UpdateDerived();
}

void ScenePhysics::UpdateDerived() {
  if (simulate_) {
    mj_forward(model_.get(), data_.get());
  } else {
    mj_kinematics(model_.get(), data_.get());  // poses of bodies, geoms, cameras and lights: all a render reads
    mj_camlight(model_.get(), data_.get());
  }
}

void ScenePhysics::SetJoint(const char* name, double value) {
  const int joint = mj_name2id(model_.get(), mjOBJ_JOINT, name);
  if (joint < 0) return;
  data_->qpos[model_->jnt_qposadr[joint]] = value;
  const int actuator = mj_name2id(model_.get(), mjOBJ_ACTUATOR, name);
  if (actuator >= 0) data_->ctrl[actuator] = value;
}

Box3 ScenePhysics::CurrentBox(int o) const {
  const int q = ObjectQpos(o);
  const DomainObject& object = domain().objects[static_cast<size_t>(o)];
  const Eigen::Vector3d moved = frame(object.container).DirectionToLocal(
      Eigen::Vector3d(data_->qpos + q) - Eigen::Vector3d(model_->qpos0 + q));
  Box3 box = object.box;
  for (int a = 0; a < 3; ++a) {
    box.min[a] += moved[a];
    box.max[a] += moved[a];
  }
  return box;
}

bool ScenePhysics::InsideOwnContainer(int o) const {
  const Box3 box = CurrentBox(o);
  const auto& in = domain().containers[static_cast<size_t>(domain().objects[static_cast<size_t>(o)].container)].interior;
  for (int a = 0; a < 3; ++a) {
    const double centre = 0.5 * (box.min[a] + box.max[a]);
    if (!(centre >= 0.0 && centre <= in[a])) return false;
  }
  return true;
}

bool ScenePhysics::ApartFrom(int o, int c) const {
  return world_.IsRemoved(o) || (domain().objects[static_cast<size_t>(o)].container != c && InsideOwnContainer(o));
}

void ScenePhysics::Step() {
  if (driver_) driver_();
  mj_step(model_.get(), data_.get());
  for (const Held& h : held_) {  // gravity moved them by g dt^2 at most: back to where they rest
    std::copy(h.qpos.begin(), h.qpos.end(), data_->qpos + ObjectQpos(h.object));
    std::fill(data_->qvel + ObjectDof(h.object), data_->qvel + ObjectDof(h.object) + 6, 0.0);
  }
  if (listener_ != nullptr) listener_->OnPhysicsFrame(PhysicsFrame{data_->time});
}

void ScenePhysics::Simulate(int steps) {
  for (int i = 0; i < steps; ++i) Step();
}

void ScenePhysics::HoldStillAllBut(int c, int o) {
  ReleaseHeld();
  const size_t n = domain().objects.size();
  std::vector<bool> held(n, false);
  for (size_t i = 0; i < n; ++i) {
    held[i] = static_cast<int>(i) != o && ApartFrom(static_cast<int>(i), c);
    if (!held[i]) continue;
    Held h{static_cast<int>(i), {}, {}, {}};
    const int q = qpos_of_object_[i], v = dof_of_object_[i];
    std::copy(data_->qpos + q, data_->qpos + q + 7, h.qpos.begin());
    std::copy(data_->qvel + v, data_->qvel + v + 6, h.qvel.begin());
    std::copy(data_->qacc_warmstart + v, data_->qacc_warmstart + v + 6, h.qacc_warmstart.begin());
    held_.push_back(h);
  }
  for (int g = 0; g < model_->ngeom; ++g) {
    const int object = ObjectOfGeom(g);
    if (object >= 0 && held[static_cast<size_t>(object)]) model_->geom_contype[g] = model_->geom_conaffinity[g] = 0;
  }
}

void ScenePhysics::ReleaseHeld() {
  for (const Held& h : held_) {
    const int q = ObjectQpos(h.object), v = ObjectDof(h.object);
    std::copy(h.qpos.begin(), h.qpos.end(), data_->qpos + q);
    std::copy(h.qvel.begin(), h.qvel.end(), data_->qvel + v);
    std::copy(h.qacc_warmstart.begin(), h.qacc_warmstart.end(), data_->qacc_warmstart + v);
  }
  held_.clear();
  std::copy(contype_.begin(), contype_.end(), model_->geom_contype);
  std::copy(conaffinity_.begin(), conaffinity_.end(), model_->geom_conaffinity);
}

void ScenePhysics::SetContactBits(int g, int contype, int conaffinity) {
  model_->geom_contype[g] = contype_[static_cast<size_t>(g)] = contype;
  model_->geom_conaffinity[g] = conaffinity_[static_cast<size_t>(g)] = conaffinity;
}

std::vector<Eigen::Vector3d> ScenePhysics::ObjectPositions() const {
  std::vector<Eigen::Vector3d> positions;
  for (int q : qpos_of_object_) positions.emplace_back(data_->qpos + q);
  return positions;
}

double ScenePhysics::LargestDisplacement(const std::vector<Eigen::Vector3d>& start, int moved) const {
  double largest = 0.0;
  for (size_t i = 0; i < qpos_of_object_.size(); ++i) {
    if (world_.IsRemoved(static_cast<int>(i)) || static_cast<int>(i) == moved) continue;
    largest = std::max(largest, (Eigen::Vector3d(data_->qpos + qpos_of_object_[i]) - start[i]).norm());
  }
  return largest;
}

void ScenePhysics::PutOnSideTable(int o, double above_floor, const Eigen::Vector4d& quat) {
  const int q = ObjectQpos(o), dof = ObjectDof(o);
  const Eigen::Vector3d slot = SideTableSlot(world_.NumRemoved());
  Eigen::Map<Eigen::Vector3d>(data_->qpos + q) = Eigen::Vector3d(slot.x(), slot.y(), slot.z() + above_floor + 1e-4);
  Eigen::Map<Eigen::Vector4d>(data_->qpos + q + 3) = quat;
  std::fill(data_->qvel + dof, data_->qvel + dof + 6, 0.0);
  mj_forward(model_.get(), data_.get());
}

}  // namespace rummage
