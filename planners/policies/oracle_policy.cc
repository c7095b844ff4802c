// Oracle: knows the true contents and takes out only what blocks the cheapest view of a target. A target becomes
// visible when one line of sight to it is clear (core/front_view.h); clearing a line means removing every object
// on it in front of the target, and removing an object first requires removing everything in front of it that
// overlaps its x range. The oracle takes the smallest such set over all targets and lines of sight, so no policy
// can find the target with fewer removals: the lower bound every table shows. It bounds items moved, not cost:
// under the volume cost model two cheap removals can cost less than the oracle's one expensive one.
#include <algorithm>
#include <functional>
#include <set>

#include "core/front_view.h"
#include "planners/policies/builtin_policies.h"
#include "planners/policies/policy_helpers.h"

namespace rummage {
namespace {

class OraclePolicy final : public Policy {
 public:
  bool needs_ground_truth() const override { return true; }

  void Reset(SearchContext& context) override {
    plan_.clear();
    const Domain& truth = *context.truth;
    size_t best_size = SIZE_MAX;
    for (size_t t = 0; t < truth.objects.size(); ++t) {
      if (truth.objects[t].type != context.target_type) continue;
      bool reachable = false;
      const std::vector<int> set = CheapestView(truth, static_cast<int>(t), &reachable);
      if (reachable && set.size() < best_size) {
        best_size = set.size();
        plan_ = set;
      }
    }
    // Front objects first, so every removal in the plan is allowed when its turn comes.
    std::sort(plan_.begin(), plan_.end(), [&](int a, int b) {
      const double ya = truth.objects[static_cast<size_t>(a)].box.min[1], yb = truth.objects[static_cast<size_t>(b)].box.min[1];
      return ya != yb ? ya < yb : a < b;
    });
    next_ = 0;
  }

  Decision Choose(SearchContext& context) override {
    while (next_ < plan_.size()) {
      const int object = plan_[next_++];
      const int c = context.truth->objects[static_cast<size_t>(object)].container;
      const std::vector<int> removable = context.RemovableObjects(c);
      if (std::find(removable.begin(), removable.end(), object) != removable.end()) {
        return Decision::Act(Action::Remove(object));
      }
    }
    // The plan is exhausted only if the world disagrees with the truth it was given; move anything.
    for (int c : ContainersWithRemovableObjects(context)) return Decision::Act(Action::Remove(LargestFrontObject(context, c)));
    return Decision::GiveUp("nothing left to move");
  }

  // reachable: whether any line of sight meets the target at all.
  static std::vector<int> CheapestView(const Domain& truth, int target, bool* reachable) {
    const DomainObject& goal = truth.objects[static_cast<size_t>(target)];
    const std::vector<int> ids = truth.ObjectsIn(goal.container);
    const ContainerGeometry& geometry = truth.containers[static_cast<size_t>(goal.container)];
    const std::array<int, 3> cells = geometry.Cells();
    const FrontViewGrid grid{cells[0], geometry.resolution, geometry.interior[1]};
    // closure(o): o and, recursively, everything that must go before o can be taken out.
    std::function<void(int, std::set<int>&)> closure = [&](int o, std::set<int>& out) {
      if (!out.insert(o).second) return;
      const Box3& box = truth.objects[static_cast<size_t>(o)].box;
      for (int other : ids) {
        const Box3& b = truth.objects[static_cast<size_t>(other)].box;
        if (other != o && BlocksRemoval(b, box)) {
          closure(other, out);
        }
      }
    };
    std::vector<int> rays;
    RaysThroughFace(grid, goal.box, &rays);
    std::vector<int> best;
    bool have = false;
    *reachable = !rays.empty();
    for (int ray : rays) {
      const double x = (ray + 0.5) * grid.resolution;
      std::set<int> needed;
      for (int other : ids) {
        const Box3& b = truth.objects[static_cast<size_t>(other)].box;
        const bool on_ray = x >= b.min[0] && x < b.max[0];
        if (other != target && on_ray && b.min[1] < goal.box.min[1]) closure(other, needed);
      }
      if (!have || needed.size() < best.size()) {
        best.assign(needed.begin(), needed.end());
        have = true;
      }
    }
    return best;
  }

 private:
  std::vector<int> plan_;
  size_t next_ = 0;
};

}  // namespace

PolicyInfo OraclePolicyInfo() {
  return {"oracle", "Knows the true contents; removes only what blocks the cheapest view of a target (lower bound)", {},
          [](const PolicyParams&) { return std::make_unique<OraclePolicy>(); }};
}

}  // namespace rummage
