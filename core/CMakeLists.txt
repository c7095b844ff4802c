rummage_library(core
  error.cc
  json_io.cc
  atomic_file.cc
  front_view.cc
  data_paths.cc
  task_id.cc)
# The source tree, where a rummage run from its build tree finds the shipped suites and models (core/data_paths.h).
set_source_files_properties(data_paths.cc PROPERTIES COMPILE_DEFINITIONS RUMMAGE_SOURCE_TREE="${PROJECT_SOURCE_DIR}")
target_include_directories(rummage_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/rummage>)
target_link_libraries(rummage_core PUBLIC nlohmann_json::nlohmann_json)
# The one version string, from project(VERSION ...).
configure_file(version.h.in ${PROJECT_BINARY_DIR}/generated/core/version.h @ONLY)
target_include_directories(rummage_core PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
