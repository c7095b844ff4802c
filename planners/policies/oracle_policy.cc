// Oracle: knows the true contents and takes out only what blocks the cheapest view of a target, so no policy can
// find the target with fewer removals: the lower bound every table shows. It bounds items moved, not cost: under
// the volume cost model two cheap removals can cost less than the oracle's one expensive one.
// - In a world that renders its looks (World::ViewWithout answers), what a removal reveals is what the world's
//   looks really show: a breadth-first search over removal sequences, each removal an object the look shows with
//   nothing in front of it, stopped at the first sequence after which a look shows a target. Its length is the
//   fewest removals any policy can make there, since every policy can take out only what it has seen and nothing
//   stands in front of. Where the world does not do what the views said (a removal pushed a neighbour, the arm
//   refused an object, a noisy detector missed one: it looks again first), it plans again from the scene as it
//   stands, without the refused objects.
// - Otherwise (the shelf world) by the front-layer model its looks follow: a target becomes visible when one line
//   of sight to it is clear (core/front_view.h); clearing a line means removing every object on it in front of the
//   target, and removing an object first requires removing everything in front of it that overlaps its x range.
//   The oracle takes the smallest such set over all targets and lines of sight.
#include <algorithm>
#include <functional>
#include <optional>
#include <set>

#include "core/front_view.h"
#include "planners/policies/builtin_policies.h"
#include "planners/policies/policy_helpers.h"

namespace rummage {
namespace {

class OraclePolicy final : public Policy {
 public:
  explicit OraclePolicy(bool front_layer) : front_layer_(front_layer) {}
  // Looks the rendered search may ask for before it leaves the trial to the front-layer model (a few seconds).
  static constexpr int kMaxViews = 4000;
  static constexpr int kLooksAgain = 5;   // at a planned object a noisy detector missed
  static constexpr int kMaxReplans = 20;  // a trial's

  bool needs_ground_truth() const override { return true; }

  void Reset(SearchContext& context) override {
    plan_.clear();
    next_ = 0;
    looks_again_ = replans_ = target_looks_ = 0;
    rendered_ = false;
    const Domain& truth = *context.truth;
    refused_.clear();
    if (std::optional<std::vector<int>> rendered = front_layer_ ? std::nullopt : FewestRemovalsInView(context, {})) {
      plan_ = std::move(*rendered);  // already in an order the world allows
      rendered_ = true;
      return;
    }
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
    refused_.insert(context.refused_objects.begin(), context.refused_objects.end());
    for (;;) {
      while (next_ < plan_.size()) {
        const int object = plan_[next_];
        const int c = context.truth->objects[static_cast<size_t>(object)].container;
        const std::vector<int> removable = context.RemovableObjects(c);
        if (std::find(removable.begin(), removable.end(), object) != removable.end()) {
          ++next_;
          looks_again_ = 0;
          return Decision::Act(Action::Remove(object));
        }
        // In view but not seen: a noisy detector missed it. Look again, a few times. (Refused: plan without it.)
        if (!rendered_ || refused_.count(object) || context.belief.Find(object) != nullptr ||
            looks_again_ >= kLooksAgain) {
          break;
        }
        ++looks_again_;
        return Decision::Act(Action::Look(c));
      }
      if (!rendered_) break;
      // The world did not do what the views said (a removal pushed a neighbour, or a detection was missed again and
      // again): plan again from the scene as it stands.
      if (++replans_ > kMaxReplans) break;
      int shown_in = -1;
      std::optional<std::vector<int>> again = FewestRemovalsInView(context, refused_, &shown_in);
      if (!again) break;
      if (again->empty()) {  // a target in view now that the detector missed: look again, a few times
        if (shown_in < 0 || target_looks_ >= kLooksAgain) break;
        ++target_looks_;
        --replans_;
        return Decision::Act(Action::Look(shown_in));
      }
      plan_ = std::move(*again);
      next_ = 0;
      looks_again_ = 0;
    }
    if (!rendered_) {  // the front-layer plan: its objects in turn, skipping those the world does not allow
      while (next_ < plan_.size()) {
        const int object = plan_[next_++];
        const int c = context.truth->objects[static_cast<size_t>(object)].container;
        const std::vector<int> removable = context.RemovableObjects(c);
        if (std::find(removable.begin(), removable.end(), object) != removable.end()) {
          return Decision::Act(Action::Remove(object));
        }
      }
    }
    // The plan is exhausted only if the world disagrees with the truth it was given; move anything.
    for (int c : ContainersWithRemovableObjects(context)) return Decision::Act(Action::Remove(LargestFrontObject(context, c)));
    return Decision::GiveUp("nothing left to move");
  }

  // The search over what the world's looks show; nullopt if the world renders none (the front-layer model applies)
  // or if the search would need more than kMaxViews looks (then that model's plan is the oracle's).
  // Objects in `refused` (the world would not take them out) are never planned. *shown_in (if given): the container
  // whose look shows a target after the plan, -1 if none can.
  static std::optional<std::vector<int>> FewestRemovalsInView(const SearchContext& context, const std::set<int>& refused,
                                                             int* shown_in = nullptr) {
    const Domain& truth = *context.truth;
    std::set<int> target_containers;
    for (const DomainObject& o : truth.objects) {
      if (o.type == context.target_type) target_containers.insert(o.container);
    }
    std::vector<bool> taken_out(truth.objects.size(), false);  // by the search so far
    for (const SeenObject& o : context.belief.seen()) {
      if (o.removed) taken_out[static_cast<size_t>(o.id)] = true;
    }
    std::optional<std::vector<int>> best;
    int views = 0;
    for (int c : target_containers) {
      // Breadth first: every sequence of `depth` removals (as sets: the order of the same removals changes nothing
      // a look shows) before any longer one, no deeper than the best found so far.
      std::vector<std::vector<int>> level = {{}};
      std::set<std::vector<int>> visited = {{}};
      for (size_t depth = 0; !level.empty() && (!best || depth < best->size()); ++depth) {
        std::vector<std::vector<int>> next;
        for (const std::vector<int>& removed : level) {
          if (++views > kMaxViews) return std::nullopt;
          const std::optional<std::vector<int>> view = context.world.ViewWithout(c, removed);
          if (!view) return std::nullopt;
          const bool shows_target = std::any_of(view->begin(), view->end(), [&](int o) {
            return truth.objects[static_cast<size_t>(o)].type == context.target_type;
          });
          if (shows_target) {
            best = removed;
            if (shown_in != nullptr) *shown_in = c;
            break;
          }
          std::vector<bool> gone = taken_out;
          for (int o : removed) gone[static_cast<size_t>(o)] = true;
          for (int o : *view) {
            if (gone[static_cast<size_t>(o)] || refused.count(o) || truth.RemovalBlocked(o, gone)) continue;
            std::vector<int> longer = removed;
            longer.push_back(o);
            std::vector<int> key = longer;
            std::sort(key.begin(), key.end());
            if (visited.insert(key).second) next.push_back(std::move(longer));
          }
        }
        if (best && best->size() == depth) break;
        level = std::move(next);
      }
    }
    if (!best) best.emplace();  // no target can be brought into view: nothing is worth moving for it
    return best;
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
  bool front_layer_;
  bool rendered_ = false;  // the plan comes from the world's views (and is made again when the world disagrees)
  std::vector<int> plan_;
  size_t next_ = 0;
  int looks_again_ = 0, replans_ = 0, target_looks_ = 0;
  std::set<int> refused_;  // objects the world refused to take out this trial
};

}  // namespace

PolicyInfo OraclePolicyInfo() {
  return {"oracle",
          "Knows the true contents; removes only what blocks the cheapest view of a target (lower bound)",
          {{"front_layer", ParamSpec::Type::kBool, 0, 0, 1,
            "Plan by the front-layer model even where the world renders its looks (the oracle before rendered "
            "views: there a strong baseline, not a lower bound)"}},
          [](const PolicyParams& p) { return std::make_unique<OraclePolicy>(p.Bool("front_layer")); }};
}

}  // namespace rummage
