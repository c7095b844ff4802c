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
  episode_test.cc
  bench_runner_test.cc
  bootstrap_test.cc
  paper_suite_test.cc
  mujoco_render_test.cc
  mujoco_world_test.cc
  object_library_test.cc
  png_image_test.cc
  urdf_to_mjcf_test.cc
  egl_device_test.cc
  motion_planning_test.cc
  arm_removal_test.cc
  arm_execution_test.cc
  ring_layout_test.cc
  pr2_demo_test.cc
  hardening_test.cc
  video_decode.cc
  video_test.cc)
target_link_libraries(rummage_tests PRIVATE rummage::inference rummage::reports rummage::planners rummage_motion rummage::shelf_sim rummage::mujoco rummage::video rummage::pr2_demo urdfdom::urdfdom_model PkgConfig::FFMPEG
  GTest::gtest GTest::gmock GTest::gtest_main)
target_compile_definitions(rummage_tests PRIVATE
  RUMMAGE_CLI_PATH="$<TARGET_FILE:rummage>"
  RUMMAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(rummage_tests rummage)

# Plugins that misbehave in one way each (tests/plugins/misbehaving_plugin.cc), for the plugin loader's tests.
set(misbehaviours throw_int null_factory data_symbol choose_throws shared_name)
set(misbehaviour_code 1)
foreach(kind ${misbehaviours})
  add_library(rummage_test_plugin_${kind} MODULE plugins/misbehaving_plugin.cc)
  target_link_libraries(rummage_test_plugin_${kind} PRIVATE rummage::planners)
  target_compile_definitions(rummage_test_plugin_${kind} PRIVATE MISBEHAVIOUR=${misbehaviour_code})
  add_dependencies(rummage_tests rummage_test_plugin_${kind})
  target_compile_definitions(rummage_tests PRIVATE
    RUMMAGE_TEST_PLUGIN_${misbehaviour_code}="$<TARGET_FILE:rummage_test_plugin_${kind}>")
  math(EXPR misbehaviour_code "${misbehaviour_code} + 1")
endforeach()
rummage_set_warnings(rummage_tests)
gtest_discover_tests(rummage_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 FIXTURES_REQUIRED no_mujoco_log)

# A real one-node Slurm cluster (root only; skipped with the reason otherwise): 4 shards, one killed and resubmitted.
add_test(NAME SlurmClusterShardedRunEqualsSingleMachine
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_cluster_test.sh $<TARGET_FILE:rummage> ${PROJECT_SOURCE_DIR})
set_tests_properties(SlurmClusterShardedRunEqualsSingleMachine PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
# bench report's plotting child dies with rummage; a full disk is one line (needs root for the tmpfs case).
add_test(NAME ReportProcessLifetimeAndFullDisk
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_process_test.sh $<TARGET_FILE:rummage> ${PROJECT_SOURCE_DIR})
set_tests_properties(ReportProcessLifetimeAndFullDisk PROPERTIES TIMEOUT 300 FIXTURES_REQUIRED no_mujoco_log)

# MuJoCo's default warning handler appends to a MUJOCO_LOG.TXT in the working folder; Rummage installs its own.
# After every test has run, no such file may exist anywhere in the source or build tree (stale ones are removed
# before the tests start, so only this run's can fail it).
set(find_logs "find '${PROJECT_SOURCE_DIR}' '${PROJECT_BINARY_DIR}' -name MUJOCO_LOG.TXT")
add_test(NAME RemoveStaleMujocoLogs COMMAND bash -c "${find_logs} -delete")
set_tests_properties(RemoveStaleMujocoLogs PROPERTIES FIXTURES_SETUP no_mujoco_log)
add_test(NAME NoMujocoLogLeftBehind COMMAND bash -c "logs=$(${find_logs}); [ -z \"$logs\" ] || { echo \"MuJoCo wrote: $logs\"; exit 1; }")
set_tests_properties(NoMujocoLogLeftBehind PROPERTIES FIXTURES_CLEANUP no_mujoco_log)

# The example plugin, built against the installed package, loaded and run by the installed rummage.
add_test(NAME PluginBuiltAgainstInstalledPackage
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plugin_install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(PluginBuiltAgainstInstalledPackage PROPERTIES TIMEOUT 600 FIXTURES_REQUIRED no_mujoco_log)

if(RUMMAGE_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
