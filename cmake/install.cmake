# Installs the rummage program, the libraries a plugin links, their headers, and a CMake package so that
# find_package(rummage) + target_link_libraries(my_plugin PRIVATE rummage::planners) works outside this repo.
include(CMakePackageConfigHelpers)

install(TARGETS rummage_core rummage_inference rummage_env rummage_planners
        EXPORT rummageTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS rummage_shelf_sim rummage_mujoco rummage_reports rummage_bench_runner
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(dir core inference env planners)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rummage/${dir}
          FILES_MATCHING PATTERN "*.h" PATTERN "plugin_example" EXCLUDE)
endforeach()
install(EXPORT rummageTargets NAMESPACE rummage:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rummage)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/rummageConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/rummageConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rummage)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rummageConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/rummageConfig.cmake ${PROJECT_BINARY_DIR}/rummageConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rummage)
