add_library(rummage_planners
  policy.cc
  episode.cc
  search_belief.cc
  policy_registry.cc
  plugin_loader.cc
  policies/policy_helpers.cc
  policies/systematic_policy.cc
  policies/greedy_container_policy.cc
  policies/removal_scoring_policy.cc
  policies/oracle_policy.cc
  policies/builtin_policies.cc)
add_library(rummage::planners ALIAS rummage_planners)
set_target_properties(rummage_planners PROPERTIES EXPORT_NAME planners)
# The World interface and domain vocabulary come from env's headers; a policy never includes a backend.
target_link_libraries(rummage_planners PUBLIC rummage::inference rummage::env PRIVATE ${CMAKE_DL_LIBS})
rummage_set_warnings(rummage_planners)

# Arm motion planning with OMPL in a URDF arm's joint space, and its time parameterisation. No MuJoCo and no World
# here: the MuJoCo world's arm removals (env/mujoco/manipulation/) give it their collision checks.
# OMPL's package files name Boost libraries that are not installed (third_party_notes/ompl.md).
add_library(rummage_motion motion/arm_chain.cc motion/joint_space_planner.cc motion/trajectory.cc)
target_include_directories(rummage_motion SYSTEM PRIVATE /usr/include/ompl-1.5)
target_link_libraries(rummage_motion PUBLIC rummage_urdf Eigen3::Eigen PRIVATE ompl)
rummage_set_warnings(rummage_motion)
