// Helpers shared by the rummage subcommands: parsing observed counts, writing outputs, printing JSON.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>

#include "inference/composition_prior.h"
#include "inference/posterior_sampler.h"

namespace rummage::cli {

// "cup=3,can=1" -> counts in the prior's type order. Empty string -> all zero.
// Throws InputError("--observed", "<type>", ...) on unknown types or bad numbers.
Eigen::VectorXd ParseObservedCounts(const std::string& text, const CompositionPrior& prior);

// Writes JSON (pretty, newline-terminated) atomically to path, or prints it when path is "-".
void WriteJson(const nlohmann::json& json, const std::string& path);

// A command's main output (e.g. MJCF text): written atomically to path, or printed when path is "-" unless a JSON
// summary takes stdout instead (json_summary).
void WriteOutput(const std::string& text, const std::string& path, bool json_summary);

// A command that did its work but whose result says something went wrong (rummage episode: a trial that ended by
// a fault outside the search). main prints "rummage: <what>" and exits with kFaultExit, after the command printed
// and wrote what it made.
class CommandFault : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
constexpr int kFaultExit = 3;

}  // namespace rummage::cli
