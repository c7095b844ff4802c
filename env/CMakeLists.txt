# The World interface, the world registry, the search task, cost models, the domain description and the Section IV
# domain generator. Backends are targets of their own; policies never link them.
add_library(rummage_env
  world.cc
  world_registry.cc
  search_task.cc
  cost_model.cc
  domain.cc
  kitchen_domains.cc)
add_library(rummage::env ALIAS rummage_env)
set_target_properties(rummage_env PROPERTIES EXPORT_NAME env)
target_link_libraries(rummage_env PUBLIC rummage::inference rummage::core PRIVATE fmt::fmt)
rummage_set_warnings(rummage_env)

# A robot's URDF, read and checked once for the MuJoCo converter and for arm planning (env/urdf/urdf_model.h).
add_library(rummage_urdf urdf/urdf_model.cc)
target_link_libraries(rummage_urdf PUBLIC urdfdom::urdfdom_model rummage::core PRIVATE console_bridge::console_bridge)
rummage_set_warnings(rummage_urdf)

add_subdirectory(shelf_sim)
add_subdirectory(mujoco)
