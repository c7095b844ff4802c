# Episode videos: a recorder (an EpisodeObserver) drawing MuJoCo views and the belief panel, encoded by
# env/media/video_writer. Apart from the runner so that the runner links no renderer.
rummage_library(video
  belief_panel.cc
  episode_recorder.cc
  frame_canvas.cc
  removal_cameras.cc
  strip_builder.cc
  trial_videos.cc
  video_scene.cc)
target_link_libraries(rummage_video PUBLIC rummage::bench_runner rummage::mujoco rummage::media PRIVATE fmt::fmt)
