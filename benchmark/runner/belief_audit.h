// The belief against the truth, at every decision of a trial: for each target object still hidden, the policy's
// P(target in its container) and the states of the belief's map in the cells of its true box. Unknown cells are
// where the packer may put a template; free or occupied cells rule the true place out, so a hidden target whose
// cells are mostly known is one the geometric model cannot account for. `rummage bench audit` runs it over a
// suite's trials and summarises where the belief excludes the truth.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "env/domain.h"
#include "planners/episode_observer.h"

namespace rummage {

struct HiddenTargetCells {
  int object = -1, container = -1;
  double p_target = 0;                     // the policy's P(target in container) at this decision
  double p_given_some = 0;                 // and that given that some container hides a target (the task's)
  size_t unknown = 0, free = 0, occupied = 0;  // cells whose centre lies inside the object's true box
  // The packer needs every column of a footprint unknown from the floor up to the template's height: the columns
  // under the true box, those where a known cell comes first below that height, and what that cell is.
  size_t columns = 0, short_by_free = 0, short_by_occupied = 0;
  // Top view of the container, a row per depth cell (front first), a character per width cell: how many cells are
  // unknown from the floor up ('0'-'9', then 'a'-'z' for 10-35; '#' where the floor cell is occupied, '.' free),
  // and in truth_view the true box's columns as '*'.
  std::vector<std::string> clearance_view, truth_view;
  // Which half of the model rules the target out: the posterior's mean share of the target type among the
  // container's hidden objects, whether its template fits the unobserved space with nothing else packed, and the
  // expected number of hidden objects that Algorithm 1 packs; from the estimate the decision used (`estimated`
  // false when it made none, as Systematic's do not).
  bool estimated = false;
  double theta_target = 0, expected_hidden = 0;
  bool template_fits = false;
  std::vector<double> seen_counts;  // the container's observed count per type
  std::vector<int> true_counts;     // and what it really holds, per type (the domain's objects)
  double KnownFraction() const;
};

struct AuditedDecision {
  int decision = 0;
  std::vector<HiddenTargetCells> targets;
};

class BeliefAudit final : public EpisodeObserver {
 public:
  // truth must outlive the audit; its boxes are where the objects were placed (physics moves them by millimetres).
  BeliefAudit(const Domain& truth, int target_type) : truth_(truth), target_type_(target_type) {}
  void OnDecision(const SearchContext& context, const Decision& decision) override;
  const std::vector<AuditedDecision>& decisions() const { return decisions_; }
  nlohmann::json ToJson() const;

 private:
  const Domain& truth_;
  int target_type_;
  std::vector<AuditedDecision> decisions_;
};

}  // namespace rummage
