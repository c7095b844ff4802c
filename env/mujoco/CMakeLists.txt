# MuJoCo scenes from domains, headless EGL rendering and perception, and the "mujoco" world kind.
rummage_library(mujoco
  egl_context.cc
  egl_device.cc
  mjcf_model.cc
  offscreen_renderer.cc
  perception.cc
  physics_health.cc
  frame_panels.cc
  mujoco_world.cc
  mujoco_world_options.cc
  mujoco_world_factory.cc
  scene_physics.cc
  robot_rig.cc
  scene_perception.cc
  scripted_remover.cc
  container_frame.cc
  object_library.cc
  scene_mjcf.cc
  urdf_to_mjcf.cc
  manipulation/arm_model.cc
  manipulation/arm_collision.cc
  manipulation/arm_ik.cc
  manipulation/arm_manipulator.cc
  manipulation/arm_remover.cc)
target_link_libraries(rummage_mujoco PUBLIC rummage::env mujoco::mujoco rummage::motion
  PRIVATE OpenGL::EGL OpenGL::OpenGL fmt::fmt)
