#include "env/motion/arm_chain.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "env/motion/urdf_model.h"

namespace rummage {

Eigen::VectorXd ArmChain::Lower() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints[static_cast<size_t>(i)].lower;
  return v;
}

Eigen::VectorXd ArmChain::Upper() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints[static_cast<size_t>(i)].upper;
  return v;
}

Eigen::VectorXd ArmChain::MaxVelocity() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints[static_cast<size_t>(i)].max_velocity;
  return v;
}

Eigen::VectorXd ArmChain::Clamp(const Eigen::VectorXd& q) const { return q.cwiseMax(Lower()).cwiseMin(Upper()); }

bool ArmChain::WithinLimits(const Eigen::VectorXd& q, double tolerance) const {
  if (q.size() != dof()) return false;
  for (int i = 0; i < dof(); ++i) {
    const ArmJoint& j = joints[static_cast<size_t>(i)];
    if (!(q[i] >= j.lower - tolerance && q[i] <= j.upper + tolerance)) return false;
  }
  return true;
}

ArmChain ReadArmChain(const std::string& urdf_path, const std::string& root_link, const std::string& tip_link) {
  const urdf::ModelInterfaceSharedPtr model = LoadCheckedUrdf(urdf_path);
  if (!model->getLink(root_link)) throw InputError(urdf_path, "link " + root_link, "no such link (the arm's root)");
  urdf::LinkConstSharedPtr link = model->getLink(tip_link);
  if (!link) throw InputError(urdf_path, "link " + tip_link, "no such link (the arm's tip)");
  ArmChain chain;
  chain.root_link = root_link;
  chain.tip_link = tip_link;
  while (link->name != root_link) {
    const urdf::JointConstSharedPtr joint = link->parent_joint;
    if (!joint) {
      throw InputError(urdf_path, "link " + tip_link, "is not below link " + root_link + " (no chain between them)");
    }
    const std::string field = "joint " + joint->name;
    if (joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::PRISMATIC ||
        joint->type == urdf::Joint::CONTINUOUS) {
      if (!joint->limits) throw InputError(urdf_path, field + " limit", "an arm joint needs a <limit> (velocity)");
      ArmJoint j;
      j.name = joint->name;
      j.max_velocity = joint->limits->velocity;
      if (!(j.max_velocity > 0.0) || !std::isfinite(j.max_velocity)) {
        throw InputError(urdf_path, field + " limit velocity", "expected a positive velocity limit");
      }
      j.continuous = joint->type == urdf::Joint::CONTINUOUS;
      j.lower = j.continuous ? -M_PI : joint->limits->lower;
      j.upper = j.continuous ? M_PI : joint->limits->upper;
      if (!(j.lower < j.upper)) throw InputError(urdf_path, field + " limit", "expected lower < upper");
      chain.joints.push_back(j);
    } else if (joint->type != urdf::Joint::FIXED) {
      throw InputError(urdf_path, field, "an arm joint must be revolute, continuous, prismatic or fixed");
    }
    link = model->getLink(joint->parent_link_name);
  }
  if (chain.joints.empty()) {
    throw InputError(urdf_path, "link " + tip_link, "no movable joint between " + root_link + " and " + tip_link);
  }
  std::reverse(chain.joints.begin(), chain.joints.end());
  return chain;
}

}  // namespace rummage
