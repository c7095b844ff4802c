#include "cli/command_common.h"

#include <charconv>
#include <iostream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace rummage::cli {

Eigen::VectorXd ParseObservedCounts(const std::string& text, const CompositionPrior& prior) {
  Eigen::VectorXd counts = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(prior.num_types()));
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError("--observed", item, "expected type=count, e.g. cup=3,can=1");
    }
    const std::string name = item.substr(0, eq);
    const std::string value = item.substr(eq + 1);
    long count = -1;
    const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), count);
    if (ec != std::errc() || end != value.data() + value.size() || count < 0) {
      throw InputError("--observed", name, "expected a non-negative integer count, got '" + value + "'");
    }
    counts[static_cast<Eigen::Index>(prior.IndexOf(name, "--observed", name))] += static_cast<double>(count);
  }
  return counts;
}

void WriteJson(const nlohmann::json& json, const std::string& path) {
  const std::string text = json.dump(2) + "\n";
  if (path == "-" || path.empty()) {
    std::cout << text;
  } else {
    WriteFileAtomically(path, text);
  }
}

void WriteOutput(const std::string& text, const std::string& path, bool json_summary) {
  if (path != "-") {
    WriteFileAtomically(path, text);
  } else if (!json_summary) {
    std::cout << text;
  }
}

}  // namespace rummage::cli
