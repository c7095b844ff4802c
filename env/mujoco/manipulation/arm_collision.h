// Is an arm configuration collision-free in the live scene? A scratch copy of the world's model and data: the
// scene's poses are copied in (SyncScene), the arm is set to q, and mj_collision finds the contacts the arm (and
// the object it holds, moved with the tool) would make. The copy's collision bits select what is checked:
//   the arm's shoulder      against everything but the robot (it sits against the torso in every pose),
//   the rest of the arm,
//   and the held object     against everything, the robot's other links included,
// and nothing else (the scene's resting contacts are not the arm's business). A contact counts when the geoms
// are closer than the clearance (MuJoCo's margin on the moving geoms), or, for the held object, which starts out
// resting on the floor board against its neighbours, when it would sink 2 mm into something.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "env/mujoco/manipulation/arm_model.h"
#include "env/mujoco/mjcf_model.h"

namespace rummage {

constexpr double kTouchPenetration = 0.005;  // metres

// What the checks count as collisions besides the arm's own contacts, as one value (ArmCollisionChecker::Expect).
struct CheckContacts {
  // The body the gripper is about to touch: contacts with it count only when the arm would sink more than
  // kTouchPenetration into it. A face grasp's finger tips press 3 mm into the front face; fingers that would cut
  // through the object's sides (a straddle too tight for it) still collide.
  int touched = -1;
  // The body the arm holds (a grasped object): it moves with the tool as it stands relative to the tool in the
  // scratch data when Expect is called, collides with everything (the robot's other links included), and its
  // contacts with the arm are not collisions.
  int held = -1;
};

class ArmCollisionChecker {
 public:
  ArmCollisionChecker(const mjModel* world, const ArmInModel& arm, double clearance = 0.005);

  // Copies every pose of the world (qpos) into the scratch data (a held body then placed by the tool again).
  void SyncScene(const mjData* world);
  // What the following checks count, replacing whatever was set before (CheckContacts{}: the arm alone). A held
  // body that is not free (it cannot be carried) is not held.
  void Expect(const CheckContacts& contacts);
  const CheckContacts& contacts() const { return contacts_; }

  // Leaves out of the checks what the arm cannot reach from where the robot now stands in the scratch data: scene
  // geoms (not the robot's, not planes) whose bounding sphere is farther than reach() + beyond from the shoulder.
  // beyond covers what else moves: the held object's size, the base backing up. Most of a check's time is
  // MuJoCo's broadphase over every body with a collidable geom, so a scene's other cupboards and the side table
  // cost every check something; left out, they cost nothing (BM_ArmCollisionCheck). Kept until the next Focus;
  // Focus(INFINITY) checks everything again. The contacts Expect set stay as they are.
  void Focus(double beyond);
  // A bound on how far any point of the arm's geoms (clearance included) gets from its shoulder joint.
  double reach() const { return reach_; }
  int focused_out() const { return focused_out_; }  // scene geoms the last Focus left out

  bool Valid(const Eigen::VectorXd& q);
  long checks() const { return checks_; }
  // What the last invalid check hit: "r_forearm_roll_link / cupboard_0" (body names).
  const std::string& last_contact() const { return last_contact_; }
  // The scratch data after the last check (poses of everything as checked), e.g. for IK.
  const mjModel* model() const { return model_.get(); }
  mjData* data() { return data_.get(); }
  const ArmInModel& arm() const { return arm_; }

 private:
  void PlaceHeld();
  void ApplyBits();  // the focused collision bits into the copy, and the held body's on top

  ArmInModel arm_;
  MjModelPtr model_;
  MjDataPtr data_;
  std::vector<uint8_t> moving_body_;  // bodies the arm moves (and the held one)
  std::vector<uint8_t> robot_body_;   // every body of the robot
  CheckContacts contacts_;
  int held_qpos_ = -1;
  Eigen::Vector3d held_pos_ = Eigen::Vector3d::Zero();   // in the tool frame
  Eigen::Vector4d held_quat_ = Eigen::Vector4d(1, 0, 0, 0);
  std::vector<int> geom_contype_, geom_conaffinity_;     // of the copy, with nothing held, focused
  std::vector<int> all_contype_, all_conaffinity_;       // the same before any Focus
  double reach_ = 0.0;
  int focused_out_ = 0;
  long checks_ = 0;
  std::string last_contact_;
};

}  // namespace rummage
