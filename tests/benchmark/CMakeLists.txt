# benchmark/: the suite runner and its records, reports, demos, videos (video_decode reads them back).
rummage_test_program(rummage_benchmark_tests
  trial_record_test.cc
  trial_outcomes_test.cc
  trial_selection_test.cc
  results_store_test.cc
  suite_runner_test.cc
  suite_options_test.cc
  bench_runner_test.cc
  bootstrap_test.cc
  tier_suite_test.cc
  calibration_test.cc
  prior_learning_test.cc
  belief_audit_test.cc
  paper_suite_test.cc
  cups_cans_demo_test.cc
  pr2_demo_test.cc
  video_parts_test.cc
  removal_cameras_test.cc
  rendered_oracle_test.cc
  video_decode.cc
  video_test.cc)
target_link_libraries(rummage_benchmark_tests PRIVATE rummage::bench_runner rummage::reports rummage::video
  rummage::pr2_demo PkgConfig::FFMPEG fmt::fmt)

# A real one-node Slurm cluster (root only; skipped with the reason otherwise): 4 shards, one killed and resubmitted.
add_test(NAME SlurmClusterShardedRunEqualsSingleMachine
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_cluster_test.sh $<TARGET_FILE:rummage> ${PROJECT_SOURCE_DIR})
set_tests_properties(SlurmClusterShardedRunEqualsSingleMachine PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
# bench report's plotting child dies with rummage; a full disk is one line (needs root for the tmpfs case).
add_test(NAME ReportProcessLifetimeAndFullDisk
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_process_test.sh $<TARGET_FILE:rummage> ${PROJECT_SOURCE_DIR})
set_tests_properties(ReportProcessLifetimeAndFullDisk PROPERTIES TIMEOUT 300 FIXTURES_REQUIRED no_mujoco_log)
