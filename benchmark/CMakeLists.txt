include(${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake)

# Plots and demonstrations that the CLI and tests share.
rummage_embed_text(cups_cans_plot kCupsCansPlotScript plots/cups_cans.py)
add_library(rummage_reports
  plots/python_plot.cc
  demos/cups_cans.cc
  ${cups_cans_plot})
add_library(rummage::reports ALIAS rummage_reports)
target_link_libraries(rummage_reports PUBLIC rummage::inference PRIVATE fmt::fmt)
rummage_set_warnings(rummage_reports)

# The suite runner and reports. It reaches worlds only through the world registry (env/world_registry.h), so it
# links no backend: the program that runs it registers the world kinds it offers.
rummage_embed_text(bench_report_plot kBenchReportPlotScript plots/bench_report.py)
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE rummage_git_revision OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT rummage_git_revision)
  set(rummage_git_revision "unknown")
endif()
add_library(rummage_bench_runner
  runner/suite.cc
  runner/trial.cc
  runner/trial_record.cc
  runner/trial_selection.cc
  runner/shards.cc
  runner/slurm.cc
  runner/results_store.cc
  runner/progress_bar.cc
  runner/suite_runner.cc
  runner/report.cc
  runner/bootstrap.cc
  runner/belief_audit.cc
  ${bench_report_plot})
add_library(rummage::bench_runner ALIAS rummage_bench_runner)
target_link_libraries(rummage_bench_runner
  PUBLIC rummage::planners rummage::env rummage::reports
  PRIVATE fmt::fmt Ceres::ceres Threads::Threads)
target_compile_definitions(rummage_bench_runner PRIVATE
  RUMMAGE_GIT_REVISION="${rummage_git_revision}" RUMMAGE_OCTOMAP_VERSION="${OCTOMAP_VERSION}")
rummage_set_warnings(rummage_bench_runner)

add_subdirectory(video)

# The paper's PR2 demonstration (rummage demo pr2): the MuJoCo world, a policy and the model together.
add_library(rummage_pr2_demo demos/pr2_search.cc)
add_library(rummage::pr2_demo ALIAS rummage_pr2_demo)
target_link_libraries(rummage_pr2_demo PUBLIC rummage::planners rummage::mujoco rummage::inference PRIVATE fmt::fmt)
rummage_set_warnings(rummage_pr2_demo)

if(RUMMAGE_BUILD_BENCHMARKS)
  add_subdirectory(micro)
endif()
