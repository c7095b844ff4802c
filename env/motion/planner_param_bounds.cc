#include "env/motion/planner_param_bounds.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>

namespace rummage {
namespace {

enum class Kind { kBool, kInteger, kReal };

struct Bounds {
  Kind kind;
  double lo = 0.0, hi = 0.0;
  bool lo_open = false;  // lo itself refused
};

constexpr double kInf = std::numeric_limits<double>::infinity();

// Upper ends follow OMPL's range suggestions where it gives one; lower ends are where the parameter stops making
// sense (a range of 0 is OMPL's "choose for me", which a suite should say by leaving the key out).
const std::map<std::string, Bounds>& Table() {
  static const std::map<std::string, Bounds> kTable = {
      {"range", {Kind::kReal, 0.0, 1e4, true}},  // joint-space distance of one extension
      {"goal_bias", {Kind::kReal, 0.0, 1.0}},
      {"rewire_factor", {Kind::kReal, 1.0, 3.0}},
      {"radius_multiplier", {Kind::kReal, 0.1, 50.0}},
      {"prune_threshold", {Kind::kReal, 0.0, 1.0}},
      {"prune_threshold_as_fractional_cost_change", {Kind::kReal, 0.0, 1.0}},
      {"border_fraction", {Kind::kReal, 0.0, 1.0}},
      {"min_valid_path_fraction", {Kind::kReal, 0.0, 1.0}},
      {"failed_expansion_score_factor", {Kind::kReal, 0.0, 1.0, true}},
      {"temp_change_factor", {Kind::kReal, 0.0, 1.0}},
      {"init_temperature", {Kind::kReal, 0.0, 1e6, true}},
      {"frontier_threshold", {Kind::kReal, 0.0, 1e4}},
      {"frontier_node_ratio", {Kind::kReal, 0.0, 1.0, true}},
      {"cost_threshold", {Kind::kReal, 0.0, kInf}},  // OMPL's default is inf: no threshold
      {"epsilon", {Kind::kReal, 0.0, 10.0}},
      {"estimated_dimension", {Kind::kReal, 1.0, 30.0}},
      {"max_nearest_neighbors", {Kind::kInteger, 1, 1000}},
      {"num_samples", {Kind::kInteger, 10, 1e6}},
      {"number_sampling_attempts", {Kind::kInteger, 10, 1e5}},
      {"ordering_batch_size", {Kind::kInteger, 1, 1e6}},
      {"samples_per_batch", {Kind::kInteger, 1, 1e6}},
      {"degree", {Kind::kInteger, 2, 20}},
      {"min_degree", {Kind::kInteger, 2, 20}},
      {"max_degree", {Kind::kInteger, 2, 20}},
      {"max_pts_per_leaf", {Kind::kInteger, 1, 200}},
      {"balanced", {Kind::kBool}},
      {"cache_cc", {Kind::kBool}},
      {"delay_collision_checking", {Kind::kBool}},
      {"delay_rewiring_to_first_solution", {Kind::kBool}},
      {"drop_unconnected_samples_on_prune", {Kind::kBool}},
      {"extended_fmt", {Kind::kBool}},
      {"find_approximate_solutions", {Kind::kBool}},
      {"focus_search", {Kind::kBool}},
      {"heuristics", {Kind::kBool}},
      {"informed_sampling", {Kind::kBool}},
      {"intermediate_states", {Kind::kBool}},
      {"nearest_k", {Kind::kBool}},
      {"new_state_rejection", {Kind::kBool}},
      {"optimality", {Kind::kBool}},
      {"ordered_sampling", {Kind::kBool}},
      {"pruned_measure", {Kind::kBool}},
      {"sample_rejection", {Kind::kBool}},
      {"stop_on_each_solution_improvement", {Kind::kBool}},
      {"tree_pruning", {Kind::kBool}},
      {"use_admissible_heuristic", {Kind::kBool}},
      {"use_graph_pruning", {Kind::kBool}},
      {"use_just_in_time_sampling", {Kind::kBool}},
      {"use_k_nearest", {Kind::kBool}},
      {"use_projected_distance", {Kind::kBool}},
      {"use_strict_queue_ordering", {Kind::kBool}},
  };
  return kTable;
}

std::string Interval(const Bounds& b) {
  const std::string hi = std::isinf(b.hi) ? "inf" : fmt::format("{:g}", b.hi);
  return fmt::format("{}{:g}, {}]", b.lo_open ? "(" : "[", b.lo, hi);
}

}  // namespace

bool HasPlannerParamBounds(const std::string& name) { return Table().count(name) > 0; }

std::string PlannerParamBoundsText(const std::string& name) {
  const auto it = Table().find(name);
  if (it == Table().end()) return "no value (Rummage has no bounds for it)";
  switch (it->second.kind) {
    case Kind::kBool: return "true or false";
    case Kind::kInteger: return "an integer in " + Interval(it->second);
    case Kind::kReal: return "a number in " + Interval(it->second);
  }
  return "";
}

std::optional<std::string> PlannerParamValueProblem(const std::string& name, const std::string& value,
                                                    std::string* ompl_text) {
  const auto it = Table().find(name);
  if (it == Table().end()) return "Rummage has no bounds for the parameter '" + name + "', so it cannot be set";
  const Bounds& b = it->second;
  const std::string wanted = "must be " + PlannerParamBoundsText(name) + ", not '" + value + "'";
  if (b.kind == Kind::kBool) {
    const bool on = value == "1" || value == "true", off = value == "0" || value == "false";
    if (!on && !off) return name + " " + wanted;
    if (ompl_text) *ompl_text = on ? "1" : "0";
    return std::nullopt;
  }
  char* end = nullptr;
  const double v = value.empty() ? std::nan("") : std::strtod(value.c_str(), &end);
  const bool number = !value.empty() && end && *end == '\0' && !std::isnan(v);
  const bool inside = number && (b.lo_open ? v > b.lo : v >= b.lo) && v <= b.hi;
  if (!inside || (b.kind == Kind::kInteger && v != std::floor(v))) return name + " " + wanted;
  if (ompl_text) *ompl_text = b.kind == Kind::kInteger ? fmt::format("{}", static_cast<long>(v)) : value;
  return std::nullopt;
}

}  // namespace rummage
