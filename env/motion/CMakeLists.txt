# The motion layer, below the worlds: the robot's URDF read and checked once (urdf_model.h), one arm's joint chain
# (arm_chain.h), OMPL planning in its joint space (joint_space_planner.h), the time parameterisation
# (trajectory.h), and where a gripper may take an object (tool_pose.h, grasps.h). No MuJoCo and no World: the
# MuJoCo world's arm (env/mujoco/manipulation/) gives it collision checks. OMPL stays behind a pimpl.
rummage_library(motion
  urdf_model.cc
  arm_chain.cc
  joint_space_planner.cc
  planner_param_bounds.cc
  trajectory.cc
  grasps.cc)
target_link_libraries(rummage_motion PUBLIC urdfdom::urdfdom_model rummage::core Eigen3::Eigen
  PRIVATE console_bridge::console_bridge ompl::ompl fmt::fmt)
