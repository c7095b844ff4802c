// Whether two results directories can be compared, and how they compare: `rummage bench report A B`. Two runs are
// comparable when they ran the same trials (trials hash: domains, targets, seeds, world options, budgets) on the
// same world files (world hash), whatever policies each ran; rows are matched by (target, policy label).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace rummage {

struct ResultsComparison {
  bool comparable = false;
  std::string reason;  // why not, one line naming both sides; "" when comparable
  // {"a": dir, "b": dir, "comparable", "reason", "rows": [{target, policy_label, trials_a, trials_b, median_a,
  // median_b, mean_cost_a, mean_cost_b, found_fraction_a, found_fraction_b}]}: rows present in both.
  nlohmann::json json;
  std::string Markdown() const;
};

// summary_*: the summaries WriteReport returned for each directory (summary.json).
ResultsComparison CompareResults(const std::string& dir_a, const nlohmann::json& summary_a, const std::string& dir_b,
                                 const nlohmann::json& summary_b);

}  // namespace rummage
