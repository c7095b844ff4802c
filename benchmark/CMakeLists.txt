include(${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake)

# Plots and demonstrations that the CLI and tests share.
rummage_embed_text(cups_cans_plot kCupsCansPlotScript plots/cups_cans.py)
rummage_library(reports
  plots/python_plot.cc
  demos/cups_cans.cc
  ${cups_cans_plot})
target_link_libraries(rummage_reports PUBLIC rummage::inference PRIVATE fmt::fmt)

# The suite runner and reports. It reaches worlds only through the world registry (env/world_registry.h), so it
# links no backend: the program that runs it registers the world kinds it offers.
rummage_embed_text(bench_report_plot kBenchReportPlotScript plots/bench_report.py)
# The git revision for results' context blocks, read at every build (not once at configure time, when it would go
# stale): generated/core/git_revision.h changes, and suite_runner.cc recompiles, only when HEAD does.
set(rummage_git_revision_header ${PROJECT_BINARY_DIR}/generated/core/git_revision.h)
add_custom_target(rummage_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${rummage_git_revision_header}
          -P ${PROJECT_SOURCE_DIR}/cmake/git_revision.cmake
  BYPRODUCTS ${rummage_git_revision_header}
  COMMENT "Reading the git revision")
rummage_library(bench_runner
  runner/suite.cc
  runner/trial.cc
  runner/prior_learning.cc
  runner/trial_env.cc
  runner/vector_env.cc
  runner/trial_record.cc
  runner/trial_outcomes.cc
  runner/trial_selection.cc
  runner/shards.cc
  runner/slurm.cc
  runner/results_store.cc
  runner/progress_bar.cc
  runner/suite_runner.cc
  runner/report.cc
  runner/calibration.cc
  runner/learning_curve.cc
  runner/results_comparison.cc
  runner/bootstrap.cc
  runner/belief_audit.cc
  ${bench_report_plot})
target_link_libraries(rummage_bench_runner
  PUBLIC rummage::planners rummage::env rummage::reports
  PRIVATE fmt::fmt Ceres::ceres Threads::Threads)
add_dependencies(rummage_bench_runner rummage_git_revision)
target_compile_definitions(rummage_bench_runner PRIVATE RUMMAGE_OCTOMAP_VERSION="${OCTOMAP_VERSION}")

add_subdirectory(video)

# The paper's PR2 demonstration (rummage demo pr2): the MuJoCo world, a policy and the model together.
rummage_library(pr2_demo demos/pr2_search.cc)
target_link_libraries(rummage_pr2_demo PUBLIC rummage::planners rummage::mujoco rummage::inference PRIVATE fmt::fmt)

if(RUMMAGE_BUILD_BENCHMARKS)
  add_subdirectory(micro)
endif()
