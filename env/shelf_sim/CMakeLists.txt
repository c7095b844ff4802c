# The geometric shelf world of the paper's Section IV and the "shelf" world kind.
rummage_library(shelf_sim shelf_world.cc)
target_link_libraries(rummage_shelf_sim PUBLIC rummage::env)
