#include "env/mujoco/manipulation/arm_model.h"

#include <algorithm>

#include "core/error.h"

namespace rummage {
namespace {

bool Below(const mjModel* m, int body, int ancestor) {
  for (int b = body; b > 0; b = m->body_parentid[b]) {
    if (b == ancestor) return true;
  }
  return ancestor == 0;
}

}  // namespace

ArmInModel BindArm(const mjModel* m, ArmChain chain, const std::string& robot_root, const std::string& source) {
  ArmInModel arm;
  const int root = mj_name2id(m, mjOBJ_BODY, robot_root.c_str());
  if (root < 0) throw InputError(source, "link " + robot_root, "the robot's root is not in the scene");
  std::vector<int> joint_bodies;
  for (const ArmJoint& j : chain.joints) {
    const int id = mj_name2id(m, mjOBJ_JOINT, j.name.c_str());
    if (id < 0) throw InputError(source, "joint " + j.name, "an arm joint is not in the scene");
    const int actuator = mj_name2id(m, mjOBJ_ACTUATOR, j.name.c_str());
    if (actuator < 0) throw InputError(source, "joint " + j.name, "an arm joint has no position actuator");
    arm.qpos.push_back(m->jnt_qposadr[id]);
    arm.dof.push_back(m->jnt_dofadr[id]);
    arm.actuator.push_back(actuator);
    joint_bodies.push_back(m->jnt_bodyid[id]);
  }
  arm.tool_body = mj_name2id(m, mjOBJ_BODY, chain.tip_link.c_str());
  if (arm.tool_body < 0) throw InputError(source, "link " + chain.tip_link, "the arm's tip is not in the scene");
  const int last = joint_bodies.back();
  for (int j = 0; j < m->njnt; ++j) {
    const int body = m->jnt_bodyid[j];
    if (std::find(joint_bodies.begin(), joint_bodies.end(), body) != joint_bodies.end() || !Below(m, body, last)) continue;
    if (m->jnt_type[j] != mjJNT_SLIDE && m->jnt_type[j] != mjJNT_HINGE) continue;
    const int actuator = mj_name2id(m, mjOBJ_ACTUATOR, mj_id2name(m, mjOBJ_JOINT, j));
    if (actuator < 0) continue;
    arm.finger_qpos.push_back(m->jnt_qposadr[j]);
    arm.finger_actuator.push_back(actuator);
    arm.finger_open = m->jnt_range[2 * j + 1];
  }
  const int first_distal = joint_bodies[static_cast<size_t>(std::min<int>(kShoulderJoints, chain.dof() - 1))];
  for (int b = 1; b < m->nbody; ++b) {
    if (!Below(m, b, root)) continue;
    arm.robot_bodies.push_back(b);
    if (Below(m, b, first_distal)) {
      arm.distal_bodies.push_back(b);
    } else if (Below(m, b, joint_bodies.front())) {
      arm.shoulder_bodies.push_back(b);
    }
  }
  arm.chain = std::move(chain);
  return arm;
}

Eigen::VectorXd ArmInModel::Get(const mjData* d) const {
  Eigen::VectorXd q(chain.dof());
  for (int i = 0; i < chain.dof(); ++i) q[i] = d->qpos[qpos[static_cast<size_t>(i)]];
  return q;
}

void ArmInModel::Set(mjData* d, const Eigen::VectorXd& q, bool ctrl) const {
  for (int i = 0; i < chain.dof(); ++i) {
    d->qpos[qpos[static_cast<size_t>(i)]] = q[i];
    if (ctrl) d->ctrl[actuator[static_cast<size_t>(i)]] = q[i];
  }
}

}  // namespace rummage
