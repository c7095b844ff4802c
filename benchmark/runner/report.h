// `rummage bench report DIR`: the table (median, interquartile range and 90th percentile of items moved per
// policy and target, found rate, containers visited, planning time, calibration error) and the paper's plots.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace rummage {

struct ReportOptions {
  std::string dir;
  bool plots = true;
};

// Reads DIR/context.json and DIR/trials.jsonl, writes DIR/report.md and DIR/summary.json (and the figures),
// returns the summary. Trials that did not find the target count as never found: a percentile they reach is null.
nlohmann::json WriteReport(const ReportOptions& options);

// Expected calibration error over 10 equal bins of the predicted probability.
// A label as part of a file name: letters, digits and "_.-" kept, anything else '_' (the plot script's file_stem
// follows the same rule for the figures' names).
std::string FileLabel(const std::string& label);

double ExpectedCalibrationError(const std::vector<double>& predicted, const std::vector<int>& truth);

}  // namespace rummage
