// `rummage bench report DIR`: the table (mean items moved and its regret to the oracle on the same domains, median,
// interquartile range and 90th percentile per policy and target, found rate, containers visited, planning time),
// calibration, paired orderings, and the paper's plots.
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

// A label as part of a file name: letters, digits and "_.-" kept, anything else '_' (the plot script's file_stem
// follows the same rule for the figures' names).
std::string FileLabel(const std::string& label);

}  // namespace rummage
