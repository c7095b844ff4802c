# The World interface, the world registry, the search task, cost models, the domain description and the Section IV
# domain generator. Backends are targets of their own; policies never link them.
rummage_library(env
  world.cc
  world_registry.cc
  search_task.cc
  cost_model.cc
  domain.cc
  kitchen_domains.cc
  noisy_detector.cc)
target_link_libraries(rummage_env PUBLIC rummage::inference rummage::core PRIVATE fmt::fmt)


add_subdirectory(motion)
add_subdirectory(media)
add_subdirectory(shelf_sim)
add_subdirectory(mujoco)
