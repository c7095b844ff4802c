# The geometric shelf world of the paper's Section IV and the "shelf" world kind.
add_library(rummage_shelf_sim shelf_world.cc)
add_library(rummage::shelf_sim ALIAS rummage_shelf_sim)
set_target_properties(rummage_shelf_sim PROPERTIES EXPORT_NAME shelf_sim)
target_link_libraries(rummage_shelf_sim PUBLIC rummage::env)
rummage_set_warnings(rummage_shelf_sim)
