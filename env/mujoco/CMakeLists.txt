# MuJoCo scenes from domains, headless EGL rendering and perception, and the "mujoco" world kind.
add_library(rummage_mujoco
  egl_context.cc
  egl_device.cc
  mjcf_model.cc
  offscreen_renderer.cc
  perception.cc
  physics_health.cc
  png_image.cc
  mujoco_world.cc
  object_library.cc
  scene_mjcf.cc
  urdf_to_mjcf.cc
  video_writer.cc)
add_library(rummage::mujoco ALIAS rummage_mujoco)
target_link_libraries(rummage_mujoco PUBLIC rummage::env mujoco::mujoco
  PRIVATE OpenGL::EGL OpenGL::OpenGL fmt::fmt rummage_urdf rummage_motion PkgConfig::FFMPEG)
rummage_set_warnings(rummage_mujoco)
