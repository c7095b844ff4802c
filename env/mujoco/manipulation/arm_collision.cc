#include "env/mujoco/manipulation/arm_collision.h"

#include <algorithm>
#include <cmath>

#include "env/mujoco/manipulation/arm_ik.h"  // ToolPoseIn

namespace rummage {
namespace {

// Collision bits of the scratch copy (MuJoCo collides two geoms when contype of one meets conaffinity of the other).
constexpr int kHitsWorld = 1, kHitsRobot = 2;
constexpr double kHeldPenetration = 0.002;  // metres

}  // namespace

ArmCollisionChecker::ArmCollisionChecker(const mjModel* world, const ArmInModel& arm, double clearance)
    : arm_(arm), model_(mj_copyModel(nullptr, world)), data_(mj_makeData(model_.get())) {
  mjModel* m = model_.get();
  moving_body_.assign(static_cast<size_t>(m->nbody), 0);
  robot_body_.assign(static_cast<size_t>(m->nbody), 0);
  std::vector<uint8_t> shoulder(static_cast<size_t>(m->nbody), 0);
  for (int b : arm_.robot_bodies) robot_body_[static_cast<size_t>(b)] = 1;
  for (int b : arm_.shoulder_bodies) moving_body_[static_cast<size_t>(b)] = shoulder[static_cast<size_t>(b)] = 1;
  for (int b : arm_.distal_bodies) moving_body_[static_cast<size_t>(b)] = 1;
  for (int g = 0; g < m->ngeom; ++g) {
    const auto b = static_cast<size_t>(m->geom_bodyid[g]);
    if (shoulder[b]) {
      m->geom_contype[g] = kHitsWorld;
      m->geom_conaffinity[g] = 0;
    } else if (moving_body_[b]) {
      m->geom_contype[g] = kHitsWorld | kHitsRobot;
      m->geom_conaffinity[g] = 0;
    } else {
      m->geom_contype[g] = 0;
      m->geom_conaffinity[g] = robot_body_[b] ? kHitsRobot : kHitsWorld;
    }
    if (moving_body_[b]) m->geom_margin[g] = clearance;
  }
  geom_contype_.assign(m->geom_contype, m->geom_contype + m->ngeom);
  geom_conaffinity_.assign(m->geom_conaffinity, m->geom_conaffinity + m->ngeom);
  all_contype_ = geom_contype_;
  all_conaffinity_ = geom_conaffinity_;
  // By the triangle inequality: each link's offsets added up along the chain from the shoulder, plus its farthest
  // geom (bodies come parents first). A joint moves its body's origin from where body_pos puts it: a slide by up to
  // its range (the fingers), a hinge away from the origin by up to twice the pivot's distance.
  std::vector<double> along(static_cast<size_t>(m->nbody), 0.0);
  for (int b = arm_.shoulder_bodies.front() + 1; b < m->nbody; ++b) {
    if (!moving_body_[static_cast<size_t>(b)]) continue;
    double moved = 0.0;
    for (int j = m->body_jntadr[b]; j >= 0 && j < m->body_jntadr[b] + m->body_jntnum[b]; ++j) {
      if (m->jnt_type[j] == mjJNT_SLIDE) moved += std::max(std::abs(m->jnt_range[2 * j]), std::abs(m->jnt_range[2 * j + 1]));
      if (m->jnt_type[j] == mjJNT_HINGE) moved += 2.0 * Eigen::Map<const Eigen::Vector3d>(m->jnt_pos + 3 * j).norm();
    }
    along[static_cast<size_t>(b)] = along[static_cast<size_t>(m->body_parentid[b])] +
                                    Eigen::Map<const Eigen::Vector3d>(m->body_pos + 3 * b).norm() + moved;
  }
  for (int g = 0; g < m->ngeom; ++g) {
    const auto b = static_cast<size_t>(m->geom_bodyid[g]);
    if (!moving_body_[b]) continue;
    reach_ = std::max(reach_, along[b] + Eigen::Map<const Eigen::Vector3d>(m->geom_pos + 3 * g).norm() +
                                  m->geom_rbound[g] + m->geom_margin[g]);
  }
}

void ArmCollisionChecker::Focus(double beyond) {
  mjModel* m = model_.get();
  mj_kinematics(m, data_.get());
  const Eigen::Vector3d shoulder(data_->xpos + 3 * arm_.shoulder_bodies.front());
  geom_contype_ = all_contype_;
  geom_conaffinity_ = all_conaffinity_;
  focused_out_ = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    // rbound 0: a plane (unbounded).
    if (robot_body_[static_cast<size_t>(m->geom_bodyid[g])] || m->geom_rbound[g] <= 0.0) continue;
    const double distance = (Eigen::Map<const Eigen::Vector3d>(data_->geom_xpos + 3 * g) - shoulder).norm();
    if (distance <= reach_ + beyond + m->geom_rbound[g]) continue;
    geom_contype_[static_cast<size_t>(g)] = geom_conaffinity_[static_cast<size_t>(g)] = 0;
    ++focused_out_;
  }
  ApplyBits();
}

void ArmCollisionChecker::SyncScene(const mjData* world) {
  std::copy(world->qpos, world->qpos + model_->nq, data_->qpos);
  if (contacts_.held >= 0) PlaceHeld();
}

void ArmCollisionChecker::Expect(const CheckContacts& contacts) {
  if (contacts_.held >= 0) moving_body_[static_cast<size_t>(contacts_.held)] = 0;
  contacts_ = contacts;
  held_qpos_ = -1;
  mjModel* m = model_.get();
  const int joint = contacts_.held >= 0 ? m->body_jntadr[contacts_.held] : -1;
  if (joint < 0 || m->jnt_type[joint] != mjJNT_FREE) {
    contacts_.held = -1;  // only free bodies can be carried
  } else {
    held_qpos_ = m->jnt_qposadr[joint];
    // Its pose in the tool's frame, as both stand in the scratch data now.
    mj_kinematics(m, data_.get());
    const ToolPose tool = ToolPoseIn(data_.get(), arm_);
    const int body = contacts_.held;
    held_pos_ = tool.rotation.transpose() * (Eigen::Map<const Eigen::Vector3d>(data_->xpos + 3 * body) - tool.position);
    double inverse[4];
    mju_negQuat(inverse, data_->xquat + 4 * arm_.tool_body);
    mju_mulQuat(held_quat_.data(), inverse, data_->xquat + 4 * body);
    moving_body_[static_cast<size_t>(body)] = 1;
  }
  ApplyBits();
}

void ArmCollisionChecker::ApplyBits() {
  std::copy(geom_contype_.begin(), geom_contype_.end(), model_->geom_contype);
  std::copy(geom_conaffinity_.begin(), geom_conaffinity_.end(), model_->geom_conaffinity);
  if (contacts_.held < 0) return;
  mjModel* m = model_.get();
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != contacts_.held) continue;
    m->geom_contype[g] = kHitsWorld | kHitsRobot;
    m->geom_conaffinity[g] = 0;
  }
}

void ArmCollisionChecker::PlaceHeld() {
  mj_kinematics(model_.get(), data_.get());
  const ToolPose tool = ToolPoseIn(data_.get(), arm_);
  Eigen::Map<Eigen::Vector3d>(data_->qpos + held_qpos_) = tool.position + tool.rotation * held_pos_;
  mju_mulQuat(data_->qpos + held_qpos_ + 3, data_->xquat + 4 * arm_.tool_body, held_quat_.data());
}

bool ArmCollisionChecker::Valid(const Eigen::VectorXd& q) {
  ++checks_;
  arm_.Set(data_.get(), q);
  if (contacts_.held >= 0) PlaceHeld();
  mj_kinematics(model_.get(), data_.get());
  mj_collision(model_.get(), data_.get());
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    const int b1 = model_->geom_bodyid[c.geom1], b2 = model_->geom_bodyid[c.geom2];
    if ((b1 == contacts_.touched || b2 == contacts_.touched) && c.dist > -kTouchPenetration) continue;
    if (!moving_body_[static_cast<size_t>(b1)] && !moving_body_[static_cast<size_t>(b2)]) continue;
    // The held object starts where it rested, on the floor board and touching its neighbours: only a real
    // penetration of it counts.
    if ((b1 == contacts_.held || b2 == contacts_.held) && c.dist > -kHeldPenetration) continue;
    // Each side by its geom's name where it has one (cupboard_0_top), else by its body's.
    const auto name = [&](int geom, int body) {
      const char* g = mj_id2name(model_.get(), mjOBJ_GEOM, geom);
      const char* b = mj_id2name(model_.get(), mjOBJ_BODY, body);
      return std::string(g != nullptr ? g : b != nullptr ? b : "world");
    };
    last_contact_ = name(c.geom1, b1) + " / " + name(c.geom2, b2);
    return false;
  }
  return true;
}

}  // namespace rummage
