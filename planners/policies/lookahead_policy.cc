// Lookahead: a belief-space tree search over removals (open-loop UCT, after POMCP), where greedy policies look one
// step deep.
//
// Each simulation draws a particle: for every container, the objects seen there plus one of Algorithm 1's packed
// configurations of its hidden contents (the posterior's samples, placed into the unobserved space), redrawn until
// some container hides a target, because the task promises one. It plays removals in the particle with the shelf
// world's occlusion and removal rules (particle_world.h) and charges their costs (the world's ActionCost for seen
// objects; a sampled object costs the mean of the seen ones in its container). Every particle plays every removal
// open now (common random numbers, so that first removals are compared on the same worlds). Below the first
// level, up to `depth` removals, a tree per first removal holds removals of seen objects by id and "dig in c"
// (take out the largest removable sampled object of c) for what a particle revealed, picked by UCB1 on cost (lower
// is better) and shared across particles. A leaf is valued by a rollout, which digs the container of the last
// removal and then the others in order of P(target in c), each until the target shows or nothing in it is unseen
// (it knows when a particle's container holds nothing more; every first removal gets the same help), mixed with
// weight `hindsight` with the cheapest view of a target in the particle (the oracle's plan, as if the particle
// were the truth). The rollout is a pessimist and hindsight an optimist; by default the weight comes from the
// belief, P(two or more containers hold a target | one does): knowing which container holds a target matters less
// when several are likely to. (On paper-fig4, hindsight 1 gives the cup 0.73x expected cost's regret but the pot
// 1.2x; the default ties expected cost on both; README, "A lookahead policy".) The decision is the
// first removal with the lowest mean cost to find the target over the particles. (Valuing a subtree by its best
// child instead of its mean, a "max backup", made it 2-4x worse on paper-fig4 domains: the lowest of noisy means
// is an optimist's estimate.)
//
// Anytime: it stops after `simulations` particles or when SearchContext::planning_budget_s is spent, whichever
// comes first, and takes its best first removal so far. With the default (unlimited) budget, it is deterministic
// by seed.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>

#include "planners/policies/builtin_policies.h"
#include "planners/policies/particle_world.h"
#include "planners/policies/policy_helpers.h"
#include "planners/policies/sampling_policy.h"

namespace rummage {
namespace {

constexpr int kRolloutLimit = 200;     // removals per rollout (the suites' max_removals)
constexpr int kTargetRedraws = 20;     // particles redrawn before one without a target is accepted

struct Settings {
  int simulations = 0, depth = 0;
  double exploration = 0, discount = 1, hindsight = 0;
  bool truth_particle = false;
};

// An action of the tree: a seen object by its id (>= 0), or "dig in container c" as -(c + 1).
using ActionKey = long;

struct Node;
struct Edge {
  int visits = 0;
  double total = 0;  // sum of the costs to the target from this action on
  std::unique_ptr<Node> child;
  double Mean() const { return total / visits; }
};
struct Node {
  int visits = 0;
  std::map<ActionKey, Edge> edges;
};

// P(at least two containers hold a target | at least one does), the containers independent with P(target in c) = p_c.
double MoreThanOneTarget(const std::vector<double>& p) {
  double none = 1.0, one = 0.0;  // over the containers so far
  for (double v : p) {
    one = one * (1.0 - v) + none * v;
    none *= 1.0 - v;
  }
  return none < 1.0 ? std::clamp((1.0 - none - one) / (1.0 - none), 0.0, 1.0) : 0.0;
}

class LookaheadPolicy final : public SamplingPolicy {
 public:
  LookaheadPolicy(const PolicyParams& params, Settings settings) : SamplingPolicy(params), settings_(settings) {}
  bool needs_ground_truth() const override { return settings_.truth_particle; }

  Decision Choose(SearchContext& context) override {
    const auto start = std::chrono::steady_clock::now();
    std::vector<double> p = TargetProbability(context, /*keep_configurations=*/true);
    std::vector<int> roots;
    for (int c = 0; c < context.world.num_containers(); ++c) {
      for (int id : context.RemovableObjects(c)) roots.push_back(id);
    }
    if (roots.empty()) return Decision::GiveUp("no object can be taken out", std::move(p));
    if (roots.size() == 1) return Decision::Act(Action::Remove(roots[0]), std::move(p));

    order_.clear();
    for (int c = 0; c < context.world.num_containers(); ++c) order_.push_back(c);
    std::stable_sort(order_.begin(), order_.end(), [&](int a, int b) { return p[static_cast<size_t>(a)] > p[static_cast<size_t>(b)]; });
    weight_ = settings_.hindsight >= 0 ? settings_.hindsight : MoreThanOneTarget(p);
    double cost_scale = 0;
    for (int id : roots) cost_scale += context.world.ActionCost(Action::Remove(id));
    cost_scale /= static_cast<double>(roots.size());

    // Every particle plays every first removal (common random numbers: the first removals are compared on the same
    // sampled worlds, which is what separates them with few particles); below the first level, UCB1 shares one
    // tree per first removal across particles.
    std::vector<Edge> first(roots.size());
    std::vector<int> root_containers;  // first removals are of seen objects: the belief knows their containers
    for (int id : roots) root_containers.push_back(context.belief.Find(id)->container);
    for (int s = 0; s < settings_.simulations; ++s) {
      if (s > 0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >=
                       context.planning_budget_s) {
        break;
      }
      const std::vector<ParticleContainer> particle = DrawParticle(context);
      for (size_t r = 0; r < roots.size(); ++r) {
        std::vector<ParticleContainer> world = particle;
        Simulate(context, world, roots[r], root_containers[r], first[r], cost_scale);
      }
    }
    std::vector<double> score;
    for (const Edge& e : first) score.push_back(e.visits ? -e.Mean() : -std::numeric_limits<double>::infinity());
    return Decision::Act(Action::Remove(roots[static_cast<size_t>(ArgmaxWithRandomTies(score, context.rng))]),
                         std::move(p));
  }

 private:
  // One sampled world: the seen objects plus a configuration per container (or the truth).
  std::vector<ParticleContainer> DrawParticle(SearchContext& context) {
    const int containers = context.world.num_containers();
    std::vector<ParticleContainer> particle;
    particle.reserve(static_cast<size_t>(containers));
    if (settings_.truth_particle) {
      const Domain& truth = *context.truth;
      for (int c = 0; c < containers; ++c) {
        std::vector<ParticleObject> objects;
        double seen_cost = 0;
        int seen_count = 0;
        for (int id : truth.ObjectsIn(c)) {
          const SeenObject* seen = context.belief.Find(id);
          if (seen != nullptr && seen->removed) continue;
          // The world prices only what has been seen; an unseen object costs the mean of the seen ones, as a
          // sampled one does.
          const double cost = seen != nullptr ? context.world.ActionCost(Action::Remove(id)) : -1.0;
          if (seen != nullptr) {
            seen_cost += cost;
            ++seen_count;
          }
          objects.push_back({truth.objects[static_cast<size_t>(id)].box, truth.objects[static_cast<size_t>(id)].type,
                             id, cost, seen != nullptr, false});
        }
        for (ParticleObject& o : objects) {
          if (o.cost < 0) o.cost = seen_count ? seen_cost / seen_count : 1.0;
        }
        particle.emplace_back(truth.containers[static_cast<size_t>(c)], std::move(objects));
      }
      return particle;
    }
    std::vector<size_t> pick(static_cast<size_t>(containers), 0);
    for (int attempt = 0; attempt <= kTargetRedraws; ++attempt) {
      bool target = false;
      for (int c = 0; c < containers; ++c) {
        const auto& configurations = Configurations(context, c);
        if (configurations.empty()) continue;
        pick[static_cast<size_t>(c)] = context.rng.Below(configurations.size());
        for (const Placement& placement : configurations[pick[static_cast<size_t>(c)]]) target |= placement.type == context.target_type;
      }
      if (target) break;
    }
    for (int c = 0; c < containers; ++c) {
      ContainerBelief& belief = context.belief.container(c);
      std::vector<ParticleObject> objects;
      double cost = 0;
      for (const SeenObject* seen : context.belief.PresentIn(c)) {
        objects.push_back({seen->box, seen->type, seen->id, context.world.ActionCost(Action::Remove(seen->id)), true, false});
        cost += objects.back().cost;
      }
      cost = objects.empty() ? 1.0 : cost / static_cast<double>(objects.size());
      const auto& configurations = Configurations(context, c);
      if (!configurations.empty()) {
        for (const Placement& placement : configurations[pick[static_cast<size_t>(c)]]) {
          objects.push_back({placement.ToBox(belief.geometry().resolution), placement.type, -1, cost, false, false});
        }
      }
      particle.emplace_back(belief.geometry(), std::move(objects));
    }
    return particle;
  }

  static const std::vector<std::vector<Placement>>& Configurations(SearchContext& context, int c) {
    return context.belief.container(c).Estimate(context.rng, /*keep_configurations=*/true).configurations;
  }

  // The actions open below the first level: removals of seen objects by id, and "dig in c" for sampled objects of
  // c that came into view.
  struct Move {
    ActionKey key;
    int container, index;
  };
  static std::vector<Move> Moves(const std::vector<ParticleContainer>& particle) {
    std::vector<Move> moves;
    for (size_t c = 0; c < particle.size(); ++c) {
      std::vector<int> sampled;
      for (int i : particle[c].Removable()) {
        const int id = particle[c].objects()[static_cast<size_t>(i)].id;
        if (id < 0) {
          sampled.push_back(i);
        } else {
          moves.push_back({id, static_cast<int>(c), i});
        }
      }
      if (!sampled.empty()) moves.push_back({-static_cast<ActionKey>(c) - 1, static_cast<int>(c), particle[c].LargestFront(sampled)});
    }
    return moves;
  }

  // One particle from one first removal (`root`, a real id) down the tree below it and on to the rollout.
  void Simulate(SearchContext& context, std::vector<ParticleContainer>& particle, int root, int root_container,
                Edge& first, double cost_scale) {
    std::vector<Edge*> path{&first};
    std::vector<double> step_cost;  // discounted cost of each step on the path
    int last_container = -1;
    bool found = false;
    double discount = 1;
    // The first removal: refused in a particle where a hidden object blocks it, which costs nothing and is not found.
    ParticleContainer& home = particle[static_cast<size_t>(root_container)];
    for (int i : home.Removable()) {
      if (home.objects()[static_cast<size_t>(i)].id != root) continue;
      step_cost.push_back(home.objects()[static_cast<size_t>(i)].cost);
      found = home.Remove(i, context.target_type);
      last_container = root_container;
      break;
    }
    if (last_container < 0) step_cost.push_back(0.0);
    discount *= settings_.discount;
    if (!first.child) first.child = std::make_unique<Node>();
    Node* node = first.child.get();
    for (int d = 1; d < settings_.depth && !found; ++d) {
      const std::vector<Move> moves = Moves(particle);
      if (moves.empty()) break;
      const Move& move = moves[Select(*node, moves, cost_scale, context.rng)];
      Edge& edge = node->edges[move.key];
      ParticleContainer& container = particle[static_cast<size_t>(move.container)];
      step_cost.push_back(discount * container.objects()[static_cast<size_t>(move.index)].cost);
      found = container.Remove(move.index, context.target_type);
      last_container = move.container;
      ++node->visits;
      path.push_back(&edge);
      discount *= settings_.discount;
      if (!edge.child) edge.child = std::make_unique<Node>();
      node = edge.child.get();
    }
    // Each edge is charged what came after it: its own step, the steps below it and the rollout.
    const double to_go_leaf = found ? 0.0 : Leaf(particle, last_container, context.target_type);
    double to_go = discount * to_go_leaf;
    for (size_t i = path.size(); i-- > 0;) {
      to_go += step_cost[i];
      path[i]->visits += 1;
      path[i]->total += to_go;
    }
  }

  // The value of a leaf: the rollout's cost, mixed with weight `hindsight` with the cheapest view of a target in the
  // particle as if its contents were known (ParticleContainer::CheapestViewCost, the oracle's plan). The rollout,
  // which digs containers to their end, is a pessimist; hindsight, which knows where the target is, an optimist.
  double Leaf(std::vector<ParticleContainer>& particle, int last_container, int target_type) const {
    double known = std::numeric_limits<double>::infinity();
    if (weight_ > 0) {
      for (const ParticleContainer& c : particle) known = std::min(known, c.CheapestViewCost(target_type));
    }
    if (weight_ >= 1 && std::isfinite(known)) return known;
    const double dug = Rollout(particle, last_container, target_type);
    return std::isfinite(known) ? weight_ * known + (1 - weight_) * dug : dug;
  }

  // UCB1 on cost: untried moves first (the first of them, in move order), then the lowest mean less the bonus.
  size_t Select(const Node& node, const std::vector<Move>& moves, double cost_scale, Rng& rng) const {
    std::vector<double> score;
    for (const Move& move : moves) {
      const auto it = node.edges.find(move.key);
      if (it == node.edges.end() || it->second.visits == 0) return static_cast<size_t>(&move - moves.data());
      const Edge& e = it->second;
      score.push_back(-(e.Mean() - settings_.exploration * cost_scale *
                                       std::sqrt(std::log(static_cast<double>(node.visits) + 1.0) / e.visits)));
    }
    return static_cast<size_t>(ArgmaxWithRandomTies(score, rng));
  }

  // The base policy below the tree: the container of the last removal first, then the others by P(target in c),
  // each dug (largest front object first) until the target shows or nothing in it is unseen. Returns the cost; a
  // target never found costs what was moved.
  double Rollout(std::vector<ParticleContainer>& particle, int first, int target_type) const {
    double cost = 0, discount = 1;
    int steps = 0;
    std::vector<int> order;
    if (first >= 0) order.push_back(first);
    for (int c : order_) {
      if (c != first) order.push_back(c);
    }
    for (int c : order) {
      ParticleContainer& container = particle[static_cast<size_t>(c)];
      while (container.HasUnseen() && steps < kRolloutLimit) {
        const std::vector<int> removable = container.Removable();
        if (removable.empty()) break;
        const int i = container.LargestFront(removable);
        cost += discount * container.objects()[static_cast<size_t>(i)].cost;
        discount *= settings_.discount;
        ++steps;
        if (container.Remove(i, target_type)) return cost;
      }
    }
    return cost;
  }

  Settings settings_;
  double weight_ = 0;  // this decision's hindsight weight
  std::vector<int> order_;
};

}  // namespace

PolicyInfo LookaheadPolicyInfo() {
  return {"lookahead",
          "Belief-space tree search (open-loop UCT over particles from the posterior, packed into the unobserved "
          "space): the removal with the lowest expected cost to find the target",
          {SamplingPolicy::SamplesParam(),
           {"simulations", ParamSpec::Type::kInt, 128, 1, 100000,
            "particles per decision, each playing every removal open now (fewer if the planning budget runs out)"},
           {"depth", ParamSpec::Type::kInt, 2, 1, 20, "removals chosen by the tree before the rollout takes over"},
           {"exploration", ParamSpec::Type::kDouble, 1.0, 0.0, 100.0,
            "UCB1 exploration constant, in units of the mean cost of a removal"},
           {"discount", ParamSpec::Type::kDouble, 1.0, 0.5, 1.0, "discount per removal on future costs"},
           {"hindsight", ParamSpec::Type::kDouble, -1.0, -1.0, 1.0,
            "weight of the hindsight value of a leaf (the cheapest view of a target, as if the particle were the "
            "truth) against the rollout's; 0 = the rollout only; negative (the default) = from the belief, P(two or more "
            "containers hold a target | one does): the likelier several are hidden, the less knowing which matters"},
           {"truth_particle", ParamSpec::Type::kBool, 0, 0, 1,
            "search the true contents as the only particle (needs the ground truth; a check of the search)"}},
          [](const PolicyParams& p) {
            Settings settings{p.Int("simulations"), p.Int("depth"), p.Double("exploration"), p.Double("discount"),
                              p.Double("hindsight"), p.Bool("truth_particle")};
            return std::make_unique<LookaheadPolicy>(p, settings);
          }};
}

}  // namespace rummage
