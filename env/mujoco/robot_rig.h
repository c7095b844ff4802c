// The robot as the MuJoCo world poses it between removals: driving its base in front of a cupboard, tucking the
// arms, raising the torso, and turning the head so that its camera looks into the cupboard (a Gauss-Newton solve of
// pan and tilt); and, for a remover that charges motion, what moving between such placements takes (RobotTravel).
// Without a robot (no robot_urdf) each cupboard's fixed camera looks and nothing moves.
#pragma once

#include <string>
#include <vector>

#include "env/mujoco/mujoco_world_options.h"
#include "env/mujoco/scene_physics.h"

namespace rummage {

// Where the robot's base, torso and head stand: the durations of its moves are worked out from these.
struct RobotPlacement {
  double x = 0.0, y = 0.0, yaw = 0.0, torso = 0.0, head_pan = 0.0, head_tilt = 0.0;
};

class RobotRig {
 public:
  // Throws InputError naming options.robot_extras when the robot has no camera options.robot_camera.
  RobotRig(ScenePhysics& physics, const MujocoWorldOptions& options);

  // The camera that shows container c: the robot's head camera, or the fixed camera of c without a robot.
  int ViewCamera(int c) const { return camera_ >= 0 ? camera_ : c; }
  int HeadCamera() const { return camera_; }  // -1 without a robot
  // The camera of the last pose (PoseToLookAt), where a picture is taken from; container 0's before any.
  int PictureCamera() const { return last_camera_ >= 0 ? last_camera_ : ViewCamera(0); }

  // Base in front of c's opening facing it (farther back for a shelf below the camera, so the board above does not
  // hide its floor), arms tucked, torso raised to a high shelf's centre, head solved so the camera's optical axis
  // meets c's interior centre. The pose depends on c alone. Returns the camera to render.
  int PoseToLookAt(int c);

  RobotPlacement PlacementNow() const;  // as the physics state has the robot

 private:
  ScenePhysics& physics_;
  double stand_off_;
  int camera_ = -1;       // the head camera, -1 without a robot
  int last_camera_ = -1;  // of the last PoseToLookAt
};

// Where the robot stands for each look, and what moving between placements takes: for a remover that charges the
// seconds the robot moves (ArmRemover), so worlds that charge no motion do no more than pose.
class RobotTravel {
 public:
  // Poses the robot for every container to learn its placements (leaving it posed for the last: the world resets
  // the state after building its parts), and reads the torso's and the head's velocity limits from the URDF.
  RobotTravel(RobotRig& rig, const std::string& urdf, int containers);

  const RobotPlacement& LookPlacement(int c) const { return look_placements_[static_cast<size_t>(c)]; }
  // Driving the base (kBaseSpeed, turning the short way at kBaseTurnSpeed), the torso, and the head (pan and tilt
  // together) at the URDF's velocity limits, one after the other.
  double Seconds(const RobotPlacement& from, const RobotPlacement& to) const;

 private:
  double torso_speed_ = 1.0, head_pan_speed_ = 1.0, head_tilt_speed_ = 1.0;
  std::vector<RobotPlacement> look_placements_;  // by container
};

}  // namespace rummage
