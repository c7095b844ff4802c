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

if(RUMMAGE_BUILD_BENCHMARKS)
  add_subdirectory(micro)
endif()
