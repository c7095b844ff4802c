#include "benchmark/runner/trial_env.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/error.h"

namespace rummage {
namespace {

// Objects stand side by side on a container's floor (env/kitchen_domains.h: no stacking), so a container holds at
// most its floor area over the smallest footprint among the catalog's types.
int MaxObjects(const std::vector<ContainerGeometry>& containers, const Catalog& catalog) {
  double smallest = std::numeric_limits<double>::infinity();
  for (const ObjectType& type : catalog.types()) smallest = std::min(smallest, type.size[0] * type.size[1]);
  double total = 0.0;
  for (const ContainerGeometry& c : containers) total += std::floor(c.interior[0] * c.interior[1] / smallest);
  return static_cast<int>(std::min<double>(total, static_cast<double>(Domain::kMaxObjects)));
}

}  // namespace

std::vector<EvalTrial> EvalSet(const SuiteSetup& setup) {
  const Suite& suite = setup.suite;
  std::vector<EvalTrial> set;
  for (int d = 0; d < suite.trials; ++d) {
    for (int t = 0; t < static_cast<int>(suite.targets.size()); ++t) {
      const TrialKey key{d, t, 0};
      EvalTrial trial;
      trial.index = static_cast<int>(set.size());
      trial.domain = d;
      trial.target = t;
      trial.target_name = suite.targets[static_cast<size_t>(t)].name;
      trial.target_label = suite.targets[static_cast<size_t>(t)].label;
      trial.world_seed = setup.WorldSeed(key);
      trial.seed = setup.TrialSeed(key);
      set.push_back(std::move(trial));
    }
  }
  return set;
}

TrialEnv::TrialEnv(const Suite& suite, const PolicyRegistry& registry, std::optional<int> trial,
                   PosteriorOptions posterior)
    : suite_(suite), setup_(suite, registry), posterior_(posterior), fixed_trial_(trial), eval_set_(EvalSet(setup_)) {
  if (suite.Learns()) {
    // An environment's episodes come in whatever order its agent asks for, so there is no sequence to learn along.
    throw InputError(suite.path, "prior_learning",
                     "a suite whose prior learns online runs with `rummage bench run`, not as an environment");
  }
  if (trial && (*trial < 0 || *trial >= static_cast<int>(eval_set_.size()))) {
    throw InputError(suite.path, "trial",
                     "trial " + std::to_string(*trial) + " is outside the suite's evaluation set [0, " +
                         std::to_string(eval_set_.size()) + ")");
  }
  max_objects_ = MaxObjects(setup_.generator.containers(), suite.catalog);
  for (const ContainerGeometry& c : setup_.generator.containers()) {
    const std::array<int, 3> cells = c.Cells();
    for (int k = 0; k < 3; ++k) {
      grid_[static_cast<size_t>(k)] = std::max(grid_[static_cast<size_t>(k)], cells[k]);
      extent_ = std::max(extent_, c.interior[static_cast<size_t>(k)]);
    }
  }
  options_.max_removals = suite.max_removals;
  options_.planning_budget_s = suite.planning_budget_s;
}

TrialEnv::~TrialEnv() = default;

void TrialEnv::ResetTo(int trial) {
  if (fixed_trial_) throw std::logic_error("ResetTo on an environment with a fixed trial");
  if (trial < 0 || trial >= static_cast<int>(eval_set_.size())) {
    throw std::invalid_argument("trial " + std::to_string(trial) + " is outside the evaluation set [0, " +
                                std::to_string(eval_set_.size()) + ")");
  }
  Start(trial, std::nullopt);
}

void TrialEnv::Reset(std::optional<uint64_t> seed) {
  int index = 0;
  if (fixed_trial_) {
    index = *fixed_trial_;
  } else if (seed) {
    index = static_cast<int>(*seed % eval_set_.size());
  } else {
    index = next_;
  }
  Start(index, seed);
}

void TrialEnv::Start(int index, std::optional<uint64_t> seed) {
  next_ = (index + 1) % static_cast<int>(eval_set_.size());
  const EvalTrial& trial = eval_set_[static_cast<size_t>(index)];
  episode_.reset();   // before the world and belief it refers to
  observer_.reset();  // and the last episode's watcher, before the world it filmed
  if (!world_ || current_ < 0 || eval_set_[static_cast<size_t>(current_)].domain != trial.domain ||
      eval_set_[static_cast<size_t>(current_)].target != trial.target) {
    world_.reset();  // one world at a time
    world_ = std::make_unique<TrialWorld>(BuildTrialWorld(setup_, TrialKey{trial.domain, trial.target, 0}));
    if (static_cast<int>(world_->domain->objects.size()) > max_objects_) {
      throw std::logic_error("domain " + std::to_string(trial.domain) + " has more objects than the bound " +
                             std::to_string(max_objects_));
    }
  }
  current_ = index;
  // A seed given with a fixed trial varies what is random in it (a noisy detector, the searcher's tie-breaks);
  // without one the trial starts as the suite's runner starts it.
  const bool vary = fixed_trial_.has_value() && seed.has_value();
  world_->world->Reset(vary ? MixSeeds(trial.world_seed, *seed) : trial.world_seed);
  rng_ = std::make_unique<Rng>(vary ? MixSeeds(trial.seed, *seed) : trial.seed);
  task_ = std::make_unique<SearchTask>(suite_.targets[static_cast<size_t>(trial.target)].type, world_->domain.get());
  belief_ = std::make_unique<SearchBelief>(setup_.prior, suite_.catalog, world_->domain->containers, posterior_);
  if (observer_maker_) {
    observer_ = observer_maker_(*world_->world, *world_->domain);
    observer_maker_ = nullptr;  // one episode
  }
  episode_ = std::make_unique<Episode>(*world_->world, *belief_, *task_, *rng_, options_, false, observer_.get());
  dirty_.assign(static_cast<size_t>(num_containers()), true);
  kept_ = EnvObservation();
}

void TrialEnv::MarkDirty(const Action& action, const StepResult& step) {
  const auto mark = [&](int c) {
    if (c >= 0 && c < num_containers()) dirty_[static_cast<size_t>(c)] = true;
  };
  if (action.kind == Action::Kind::kLook) mark(action.container);
  if (action.kind == Action::Kind::kRemove) {
    if (const SeenObject* seen = belief_->Find(action.object)) mark(seen->container);
  }
  for (const ObjectSighting& o : step.observation.objects) mark(o.container);
  for (const FreeSpaceSighting& f : step.observation.free_space) mark(f.container);
  for (const PointCloudSighting& p : step.observation.clouds) mark(p.container);
}

void TrialEnv::Require(bool started_only) const {
  if (!episode_) throw std::logic_error("the environment has no episode: call reset() first");
  if (!started_only && episode_->done()) {
    throw std::logic_error("the episode is over (" + std::string(EpisodeStatusName(episode_->result().status)) +
                           "): call reset() to start another");
  }
}

Action TrialEnv::ActionAt(int index) const {
  if (index < 0 || index >= num_actions()) {
    throw std::invalid_argument("action " + std::to_string(index) + " is outside the action space [0, " +
                                std::to_string(num_actions()) + ")");
  }
  return index < max_objects_ ? Action::Remove(index) : Action::Look(index - max_objects_);
}

int TrialEnv::ActionIndex(const Action& action) const {
  if (action.kind == Action::Kind::kLook) {
    return action.container >= 0 && action.container < num_containers() ? max_objects_ + action.container : -1;
  }
  return action.object >= 0 && action.object < max_objects_ ? action.object : -1;
}

EnvStepResult TrialEnv::Step(int action) {
  const Action chosen = ActionAt(action);
  Require(false);
  const double cost_before = episode_->result().cost;
  const StepResult* step = episode_->Apply(Decision::Act(chosen));
  if (step != nullptr) {
    MarkDirty(chosen, *step);
  } else {
    dirty_.assign(dirty_.size(), true);  // nothing stepped that says what changed: convert everything again
  }
  EnvStepResult out;
  out.reward = -(episode_->result().cost - cost_before);
  if (step != nullptr) {
    out.refused = !step->ok;
    out.refusal = step->info.refusal;
    out.refusal_text = step->info.refusal_text;
    out.info = step->info;
  }
  if (episode_->done()) {
    out.truncated = episode_->result().status == EpisodeStatus::kBudget;
    out.terminated = !out.truncated;
  }
  return out;
}

std::vector<uint8_t> TrialEnv::ActionMask() const {
  Require(true);
  std::vector<uint8_t> mask(static_cast<size_t>(num_actions()), 0);
  if (episode_->done()) return mask;
  SearchContext& context = const_cast<Episode&>(*episode_).context();
  for (int c = 0; c < num_containers(); ++c) {
    for (int id : context.RemovableObjects(c)) {
      if (id >= 0 && id < max_objects_) mask[static_cast<size_t>(id)] = 1;
    }
    mask[static_cast<size_t>(max_objects_ + c)] = 1;
  }
  return mask;
}

EnvObservation TrialEnv::Observe() {
  Require(true);
  EnvObservation obs;
  const size_t m = static_cast<size_t>(max_objects_);
  const size_t containers = static_cast<size_t>(num_containers());
  SearchContext& context = episode_->context();
  const int target = context.target_type;
  for (size_t c = 0; c < containers; ++c) {
    obs.p_target.push_back(belief_->container(static_cast<int>(c)).Estimate(context.rng).p_in[static_cast<size_t>(target)]);
  }
  obs.object_seen.assign(m, 0);
  obs.object_removed.assign(m, 0);
  obs.object_type.assign(m, -1);
  obs.object_container.assign(m, -1);
  obs.object_box.assign(m * 6, 0.0);
  for (const SeenObject& seen : belief_->seen()) {
    if (seen.id < 0 || seen.id >= max_objects_) continue;
    const size_t i = static_cast<size_t>(seen.id);
    obs.object_seen[i] = 1;
    obs.object_removed[i] = seen.removed ? 1 : 0;
    obs.object_type[i] = seen.type;
    obs.object_container[i] = seen.container;
    for (int k = 0; k < 3; ++k) {
      obs.object_box[i * 6 + static_cast<size_t>(k)] = seen.box.min[k];
      obs.object_box[i * 6 + 3 + static_cast<size_t>(k)] = seen.box.max[k];
    }
  }
  const size_t gx = static_cast<size_t>(grid_[0]), gy = static_cast<size_t>(grid_[1]), gz = static_cast<size_t>(grid_[2]);
  const size_t per_container = gx * gy * gz;
  if (kept_.unobserved.size() != containers * per_container) kept_.unobserved.assign(containers * per_container, 0);
  for (size_t c = 0; c < containers; ++c) {
    if (!dirty_[c]) continue;
    dirty_[c] = false;
    uint8_t* cells_out = kept_.unobserved.data() + c * per_container;
    std::fill(cells_out, cells_out + per_container, 0);
    const OccupancyGrid& grid = belief_->container(static_cast<int>(c)).Grid();  // the one the estimate packed
    const std::array<int, 3>& cells = grid.cells();
    for (int i = 0; i < cells[0]; ++i) {
      for (int j = 0; j < cells[1]; ++j) {
        for (int k = 0; k < cells[2]; ++k) {
          if (grid.at(i, j, k) == CellState::kUnknown) {
            cells_out[(static_cast<size_t>(i) * gy + static_cast<size_t>(j)) * gz + static_cast<size_t>(k)] = 1;
          }
        }
      }
    }
  }
  obs.unobserved = kept_.unobserved;
  return obs;
}

const EvalTrial& TrialEnv::trial() const {
  Require(true);
  return eval_set_[static_cast<size_t>(current_)];
}

const EpisodeResult& TrialEnv::result() const {
  Require(true);
  return episode_->result();
}

SearchContext& TrialEnv::context() {
  Require(true);
  return episode_->context();
}

World& TrialEnv::world() {
  Require(true);
  return *world_->world;
}

const Domain& TrialEnv::domain() const {
  Require(true);
  return *world_->domain;
}

}  // namespace rummage
