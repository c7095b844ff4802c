include(GoogleTest)

# One executable for all unit suites keeps link time down on two cores; ctest still lists every test.
add_executable(rummage_tests
  test_helpers.cc
  catalog_test.cc
  composition_prior_test.cc
  prior_fit_test.cc
  mcmc_diagnostics_test.cc
  posterior_sampler_test.cc
  unobserved_space_test.cc
  packing_test.cc
  contents_estimate_test.cc
  cups_cans_demo_test.cc
  cli_test.cc
  shelf_world_test.cc
  policies_test.cc
  bench_runner_test.cc
  paper_suite_test.cc
  mujoco_render_test.cc
  mujoco_world_test.cc
  object_library_test.cc
  png_image_test.cc
  urdf_to_mjcf_test.cc)
target_link_libraries(rummage_tests PRIVATE rummage::inference rummage::reports rummage::planners rummage::shelf_sim rummage::mujoco urdfdom::urdfdom_model PkgConfig::FFMPEG
  GTest::gtest GTest::gmock GTest::gtest_main)
target_compile_definitions(rummage_tests PRIVATE
  RUMMAGE_CLI_PATH="$<TARGET_FILE:rummage>"
  RUMMAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(rummage_tests rummage)
rummage_set_warnings(rummage_tests)
gtest_discover_tests(rummage_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The example plugin, built against the installed package, loaded and run by the installed rummage.
add_test(NAME PluginBuiltAgainstInstalledPackage
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plugin_install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(PluginBuiltAgainstInstalledPackage PROPERTIES TIMEOUT 600)
