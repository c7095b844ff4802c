add_library(rummage_core
  error.cc
  json_io.cc
  atomic_file.cc
  front_view.cc)
add_library(rummage::core ALIAS rummage_core)
set_target_properties(rummage_core PROPERTIES EXPORT_NAME core)
target_include_directories(rummage_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/rummage>)
target_link_libraries(rummage_core PUBLIC nlohmann_json::nlohmann_json)
rummage_set_warnings(rummage_core)
# The one version string, from project(VERSION ...).
configure_file(version.h.in ${PROJECT_BINARY_DIR}/generated/core/version.h @ONLY)
target_include_directories(rummage_core PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
