# The World interface (world.h, header only), the domain description and the Section IV domain generator.
add_library(rummage_env
  domain.cc
  kitchen_domains.cc)
add_library(rummage::env ALIAS rummage_env)
set_target_properties(rummage_env PROPERTIES EXPORT_NAME env)
target_link_libraries(rummage_env PUBLIC rummage::inference rummage::core PRIVATE fmt::fmt)
rummage_set_warnings(rummage_env)

# Backends, each its own target; policies never link them.
add_subdirectory(shelf_sim)
add_subdirectory(mujoco)
