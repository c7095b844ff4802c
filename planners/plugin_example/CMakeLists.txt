# An example policy plugin, built outside the Rummage tree against the installed package:
#   cmake -S planners/plugin_example -B build-plugin -DCMAKE_PREFIX_PATH=<rummage prefix> && cmake --build build-plugin
#   rummage bench run my-suite.json -o results --plugin build-plugin/librummage_example_plugin.so
cmake_minimum_required(VERSION 3.25)
project(rummage_example_plugin LANGUAGES CXX)
# No C++ standard set here: rummage::planners passes on the C++20 its headers need.
find_package(rummage 0.2 REQUIRED)
add_library(rummage_example_plugin MODULE nearest_container_policy.cc)
target_link_libraries(rummage_example_plugin PRIVATE rummage::planners)
# Only for Rummage's own test of the ABI check: pretend to be built for another plugin ABI.
if(DEFINED EXAMPLE_PLUGIN_ABI)
  target_compile_definitions(rummage_example_plugin PRIVATE EXAMPLE_PLUGIN_ABI=${EXAMPLE_PLUGIN_ABI})
endif()
