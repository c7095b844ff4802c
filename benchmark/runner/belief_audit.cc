#include "benchmark/runner/belief_audit.h"

#include <algorithm>
#include <cmath>

#include "inference/occupancy_grid.h"
#include "planners/policy.h"
#include "planners/search_belief.h"

namespace rummage {

double HiddenTargetCells::KnownFraction() const {
  const size_t all = unknown + free + occupied;
  return all == 0 ? 0.0 : static_cast<double>(free + occupied) / static_cast<double>(all);
}

void BeliefAudit::OnDecision(const SearchContext& context, const Decision& decision) {
  AuditedDecision audited;
  const std::vector<double> given_some = ProbabilityGivenSomeTarget(decision.p_target);
  audited.decision = static_cast<int>(decisions_.size());
  for (int c = 0; c < context.belief.num_containers(); ++c) {
    const std::vector<int> ids = truth_.ObjectsIn(c);
    const bool any = std::any_of(ids.begin(), ids.end(), [&](int id) {
      return truth_.objects[static_cast<size_t>(id)].type == target_type_ && context.belief.Find(id) == nullptr;
    });
    if (!any) continue;
    ContainerBelief& belief = context.belief.container(c);
    const OccupancyGrid& grid = belief.Grid();  // the one Packing is built from
    const double r = grid.resolution();
    // What every hidden target of this container shares: the decision's probabilities, its estimate (only what the
    // decision itself estimated: estimating here would change what the trial draws next), the fit, the counts.
    HiddenTargetCells shared;
    shared.container = c;
    shared.p_target = static_cast<size_t>(c) < decision.p_target.size() ? decision.p_target[static_cast<size_t>(c)] : 0.0;
    shared.p_given_some = static_cast<size_t>(c) < given_some.size() ? given_some[static_cast<size_t>(c)] : 0.0;
    if (const ContentsEstimate* estimate = belief.CachedEstimate()) {
      shared.estimated = true;
      shared.theta_target = estimate->theta_mean[static_cast<size_t>(target_type_)];
      shared.expected_hidden = estimate->expected_hidden;
    }
    shared.template_fits = belief.Packing().fits_empty(target_type_);
    shared.seen_counts.assign(belief.counts().data(), belief.counts().data() + belief.counts().size());
    shared.true_counts.assign(shared.seen_counts.size(), 0);
    for (int id : ids) {
      const int type = truth_.objects[static_cast<size_t>(id)].type;
      if (type >= 0 && static_cast<size_t>(type) < shared.true_counts.size()) ++shared.true_counts[static_cast<size_t>(type)];
    }
    for (int id : ids) {
      const DomainObject& object = truth_.objects[static_cast<size_t>(id)];
      if (object.type != target_type_ || context.belief.Find(id) != nullptr) continue;
      HiddenTargetCells cells = shared;
      cells.object = id;
      std::array<int, 3> from{}, to{};
      for (int a = 0; a < 3; ++a) {  // cells whose centre (i + 1/2) r lies in [min, max]
        from[a] = std::max(0, static_cast<int>(std::ceil(object.box.min[a] / r - 0.5)));
        to[a] = std::min(grid.cells()[a] - 1, static_cast<int>(std::floor(object.box.max[a] / r - 0.5)));
      }
      for (int k = from[2]; k <= to[2]; ++k) {
        for (int j = from[1]; j <= to[1]; ++j) {
          for (int i = from[0]; i <= to[0]; ++i) {
            const CellState state = grid.at(i, j, k);
            (state == CellState::kUnknown ? cells.unknown : state == CellState::kFree ? cells.free : cells.occupied)++;
          }
        }
      }
      const int height = std::min(grid.cells()[2], static_cast<int>(std::ceil((object.box.max[2] - object.box.min[2]) / r - 1e-9)));
      for (int j = from[1]; j <= to[1]; ++j) {
        for (int i = from[0]; i <= to[0]; ++i) {
          ++cells.columns;
          for (int k = 0; k < height; ++k) {
            const CellState state = grid.at(i, j, k);
            if (state == CellState::kUnknown) continue;
            (state == CellState::kFree ? cells.short_by_free : cells.short_by_occupied)++;
            break;
          }
        }
      }
      for (int j = 0; j < grid.cells()[1]; ++j) {
        std::string row, truth;
        for (int i = 0; i < grid.cells()[0]; ++i) {
          int clear = 0;
          while (clear < grid.cells()[2] && grid.at(i, j, clear) == CellState::kUnknown) ++clear;
          const CellState floor = grid.at(i, j, 0);
          row += floor == CellState::kOccupied ? '#' : floor == CellState::kFree ? '.'
                 : clear < 10                  ? static_cast<char>('0' + clear)
                                               : static_cast<char>('a' + std::min(clear - 10, 25));
          truth += i >= from[0] && i <= to[0] && j >= from[1] && j <= to[1] ? '*' : ' ';
        }
        cells.clearance_view.push_back(row);
        cells.truth_view.push_back(truth);
      }
      audited.targets.push_back(cells);
    }
  }
  decisions_.push_back(std::move(audited));
}

nlohmann::json BeliefAudit::ToJson() const {
  nlohmann::json out = nlohmann::json::array();
  for (const AuditedDecision& d : decisions_) {
    nlohmann::json targets = nlohmann::json::array();
    for (const HiddenTargetCells& t : d.targets) {
      targets.push_back({{"object", t.object},
                         {"container", t.container},
                         {"p_target", t.p_target},
                         {"p_given_some", t.p_given_some},
                         {"theta_target", t.estimated ? nlohmann::json(t.theta_target) : nlohmann::json()},
                         {"expected_hidden", t.estimated ? nlohmann::json(t.expected_hidden) : nlohmann::json()},
                         {"template_fits", t.template_fits},
                         {"seen_counts", t.seen_counts},
                         {"true_counts", t.true_counts},
                         {"unknown", t.unknown},
                         {"free", t.free},
                         {"occupied", t.occupied},
                         {"columns", t.columns},
                         {"short_by_free", t.short_by_free},
                         {"short_by_occupied", t.short_by_occupied},
                         {"clearance_view", t.clearance_view},
                         {"truth_view", t.truth_view}});
    }
    out.push_back({{"decision", d.decision}, {"hidden_targets", targets}});
  }
  return out;
}

}  // namespace rummage
