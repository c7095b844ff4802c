# Installs the rummage program, the libraries a plugin links, their headers, and a CMake package so that
# find_package(rummage) + target_link_libraries(my_plugin PRIVATE rummage::planners) works outside this repo.
include(CMakePackageConfigHelpers)

install(TARGETS rummage_core rummage_inference rummage_env rummage_planners
        EXPORT rummageTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS rummage_shelf_sim rummage_mujoco rummage_motion rummage_media rummage_reports rummage_bench_runner rummage_video
        rummage_pr2_demo
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The plugin API (policy and its context, belief, world, registries, episode loop, plugin entry point) and the
# headers it includes, nothing else: internals such as the reference packer or the policies' helpers stay private.
set(rummage_plugin_api_headers
  planners/plugin.h planners/policy.h planners/policy_registry.h planners/search_belief.h planners/episode.h
  planners/episode_observer.h
  env/world.h env/world_registry.h env/domain.h env/search_task.h env/cost_model.h
  inference/catalog.h inference/composition_prior.h inference/container.h inference/container_belief.h
  inference/contents_estimate.h inference/occupancy_grid.h inference/packing.h inference/posterior_mode.h
  inference/posterior_sampler.h inference/unobserved_space.h inference/limits.h
  core/box.h core/enum_names.h core/error.h core/option_problem.h core/registry.h core/json_io.h core/random.h)
# tests/plugin_abi_test.cc hashes these headers against planners/plugin_abi.txt (a comma-separated list: a ";" would
# split the compile definition).
string(REPLACE ";" "," RUMMAGE_PLUGIN_API_HEADERS "${rummage_plugin_api_headers}")
foreach(header ${rummage_plugin_api_headers})
  get_filename_component(dir ${header} DIRECTORY)
  install(FILES ${PROJECT_SOURCE_DIR}/${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rummage/${dir})
endforeach()
install(FILES ${PROJECT_BINARY_DIR}/generated/core/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rummage/core)
install(EXPORT rummageTargets NAMESPACE rummage:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rummage)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/rummageConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/rummageConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rummage)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rummageConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/rummageConfig.cmake ${PROJECT_BINARY_DIR}/rummageConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rummage)
# The shipped data, so that an installed rummage runs on its own (core/data_paths.h): the catalog and object assets,
# the robot, the training containers and the demo under share/rummage/models, the suites under
# share/rummage/benchmark/suites (the same layout as the source tree, so the suites' ../../models/... paths hold).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models DESTINATION ${CMAKE_INSTALL_DATADIR}/rummage)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/benchmark/suites DESTINATION ${CMAKE_INSTALL_DATADIR}/rummage/benchmark)
