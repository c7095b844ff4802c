add_library(rummage_shelf_sim shelf_world.cc)
add_library(rummage::shelf_sim ALIAS rummage_shelf_sim)
target_link_libraries(rummage_shelf_sim PUBLIC rummage::env)
rummage_set_warnings(rummage_shelf_sim)
