# env/ and its subfolders: the world interface (here), the motion layer (motion/), the shelf world (shelf_sim/),
# PNG and video encoding (media/), the MuJoCo world (mujoco/) and its arm (mujoco/manipulation/).
rummage_test_program(rummage_env_tests
  world_test.cc
  motion/motion_planning_test.cc
  media/png_image_test.cc
  shelf_sim/shelf_world_test.cc
  mujoco/mujoco_render_test.cc
  mujoco/mujoco_world_test.cc
  mujoco/object_library_test.cc
  mujoco/urdf_to_mjcf_test.cc
  mujoco/egl_device_test.cc
  mujoco/ring_layout_test.cc
  noisy_detector_test.cc
  kitchen_tiers_test.cc
  mujoco/manipulation/removal_plan_test.cc
  mujoco/manipulation/arm_removal_test.cc
  mujoco/manipulation/arm_execution_test.cc)
target_link_libraries(rummage_env_tests PRIVATE rummage::motion rummage::media rummage::bench_runner urdfdom::urdfdom_model
  PkgConfig::FFMPEG)
