#include "env/motion/joint_space_planner.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/stride/STRIDE.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/error.h"
#include "core/random.h"
#include "env/motion/planner_param_bounds.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace rummage {
namespace {

using PlannerMaker = ob::PlannerPtr (*)(const ob::SpaceInformationPtr&);

template <typename P>
ob::PlannerPtr Make(const ob::SpaceInformationPtr& si) {
  return std::make_shared<P>(si);
}

// OMPL 1.5.2's BIT* defaults to its k-nearest variant and warns when that is named "BITstar", its default name.
ob::PlannerPtr MakeBitStar(const ob::SpaceInformationPtr& si) { return std::make_shared<og::BITstar>(si, "kBITstar"); }

// OMPL has no planner factory by name; these are its geometric planners that need nothing but a state space
// (the projection-based ones use the space's default projection).
const std::map<std::string, PlannerMaker>& Planners() {
  static const std::map<std::string, PlannerMaker> kPlanners = {
      {"rrtconnect", &Make<og::RRTConnect>}, {"rrt", &Make<og::RRT>},
      {"rrtstar", &Make<og::RRTstar>},       {"informedrrtstar", &Make<og::InformedRRTstar>},
      {"bitrrt", &Make<og::BiTRRT>},         {"trrt", &Make<og::TRRT>},
      {"lbtrrt", &Make<og::LBTRRT>},         {"lazyrrt", &Make<og::LazyRRT>},
      {"prm", &Make<og::PRM>},               {"prmstar", &Make<og::PRMstar>},
      {"lazyprm", &Make<og::LazyPRM>},       {"lazyprmstar", &Make<og::LazyPRMstar>},
      {"kpiece1", &Make<og::KPIECE1>},       {"bkpiece1", &Make<og::BKPIECE1>},
      {"lbkpiece1", &Make<og::LBKPIECE1>},   {"est", &Make<og::EST>},
      {"biest", &Make<og::BiEST>},           {"projest", &Make<og::ProjEST>},
      {"sbl", &Make<og::SBL>},               {"stride", &Make<og::STRIDE>},
      {"fmt", &Make<og::FMT>},               {"bfmt", &Make<og::BFMT>},
      {"pdst", &Make<og::PDST>},             {"bitstar", &MakeBitStar},
  };
  return kPlanners;
}

// OMPL prints its progress ("Created 123 states") to stdout; only its warnings and errors matter to a suite, and
// they go to stderr.
void QuietOmpl() {
  static const bool once = [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    return true;
  }();
  (void)once;
}

// A uniform sampler seeded by the plan that asks for it (OMPL's own samplers take their seeds from a process-wide
// sequence).
class SeededSampler final : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, uint32_t seed) : ob::RealVectorStateSampler(space) { rng_.setLocalSeed(seed); }
};

class SeededSimplifier final : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, uint32_t seed) : og::PathSimplifier(si) { rng_.setLocalSeed(seed); }
};

constexpr int kSimplifyRounds = 5;
constexpr int kMaxWorkLimit = 10000000;

std::string UnknownPlanner(const std::string& name) {
  std::string known;
  for (const auto& [n, unused] : Planners()) known += (known.empty() ? "" : ", ") + n;
  return "unknown planner '" + name + "' (known: " + known + ")";
}

ob::PlannerPtr MakePlanner(const std::string& name, const ob::SpaceInformationPtr& si, const std::string& source) {
  const auto it = Planners().find(name);
  if (it == Planners().end()) throw InputError(source, "planner", UnknownPlanner(name));
  return it->second(si);
}

ob::SpaceInformationPtr MakeSpace(const ArmChain& chain) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(chain.dof()));
  ob::RealVectorBounds bounds(static_cast<unsigned>(chain.dof()));
  for (int i = 0; i < chain.dof(); ++i) {
    bounds.setLow(static_cast<unsigned>(i), chain.joints[static_cast<size_t>(i)].lower);
    bounds.setHigh(static_cast<unsigned>(i), chain.joints[static_cast<size_t>(i)].upper);
  }
  space->setBounds(bounds);
  return std::make_shared<ob::SpaceInformation>(space);
}

// Sets settings.params on the planner; the first unknown name or refused value, keyed by the parameter's name. Our
// bounds (planner_param_bounds.h) decide first: OMPL's ParamSet takes any number it can parse.
std::optional<OptionProblem> ApplyParams(ob::Planner& planner, const PlannerSettings& settings) {
  for (const auto& [name, value] : settings.params) {
    if (!planner.params().hasParam(name)) {
      std::string known;
      for (const auto& [n, unused] : planner.params().getParams()) known += (known.empty() ? "" : ", ") + n;
      return OptionProblem{name, "planner " + settings.planner + " has no parameter '" + name + "' (it has: " + known + ")"};
    }
    std::string ompl_text;
    if (std::optional<std::string> bad = PlannerParamValueProblem(name, value, &ompl_text)) {
      return OptionProblem{name, "planner " + settings.planner + ": " + *bad};
    }
    bool set = false;
    try {
      set = planner.params().setParam(name, ompl_text);
    } catch (const std::exception&) {  // OMPL throws when the text is no number
    }
    if (!set) return OptionProblem{name, "planner " + settings.planner + " refuses the value '" + value + "'"};
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> UnknownPlannerProblem(const std::string& planner) {
  if (Planners().count(planner)) return std::nullopt;
  return UnknownPlanner(planner);
}

std::optional<OptionProblem> PlannerSettings::Problem() const {
  if (std::optional<std::string> unknown = UnknownPlannerProblem(planner)) return OptionProblem{"planner", *unknown};
  if (!(work_limit >= 100 && work_limit <= kMaxWorkLimit)) {
    return OptionProblem{"work_limit", "work_limit must be an integer in [100, " + std::to_string(kMaxWorkLimit) +
                                           "] validity checks"};
  }
  if (!(time_limit > 0.0 && time_limit <= 60.0)) return OptionProblem{"time_limit", "time_limit must be in (0, 60] seconds"};
  if (!(resolution > 0.0 && resolution <= 0.1)) return OptionProblem{"resolution", "resolution must be in (0, 0.1]"};
  if (std::optional<OptionProblem> param = PlannerParamsProblem(*this)) {
    return OptionProblem{"params." + param->key, param->message};
  }
  return std::nullopt;
}

std::optional<OptionProblem> PlannerParamsProblem(const PlannerSettings& settings) {
  if (settings.params.empty() || UnknownPlannerProblem(settings.planner)) return std::nullopt;
  QuietOmpl();
  // A one-joint space: the planner's parameter set is all that is asked of it.
  ArmChain joint;
  joint.joints.resize(1);
  joint.joints[0].lower = 0.0;
  joint.joints[0].upper = 1.0;
  const ob::SpaceInformationPtr si = MakeSpace(joint);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  return ApplyParams(*MakePlanner(settings.planner, si, "planner settings"), settings);
}

const char* PlanStatusName(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSolved: return "solved";
    case PlanStatus::kInvalidStart: return "invalid_start";
    case PlanStatus::kInvalidGoal: return "invalid_goal";
    case PlanStatus::kWorkLimit: return "work_limit";
    case PlanStatus::kTimeout: return "timeout";
  }
  return "unknown";
}

struct JointSpacePlanner::Impl {
  ArmChain chain;
  StateValidity valid;
  PlannerSettings settings;
  std::string source;
  ob::SpaceInformationPtr si;
  long checks = 0;
  uint64_t sampler_seed = 0;  // the running plan's; every sampler it allocates takes the next one
  Eigen::VectorXd scratch;

  bool Valid(const ob::State* state) {
    const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    for (int i = 0; i < chain.dof(); ++i) scratch[i] = s->values[i];
    ++checks;
    return valid(scratch);
  }
  void Set(ob::State* state, const Eigen::VectorXd& q) const {
    auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    for (int i = 0; i < chain.dof(); ++i) s->values[i] = q[i];
  }
  Eigen::VectorXd Get(const ob::State* state) const {
    const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    Eigen::VectorXd q(chain.dof());
    for (int i = 0; i < chain.dof(); ++i) q[i] = s->values[i];
    return q;
  }
};

JointSpacePlanner::JointSpacePlanner(ArmChain chain, StateValidity valid, PlannerSettings settings,
                                     const std::string& source)
    : impl_(std::make_unique<Impl>()) {
  QuietOmpl();
  if (std::optional<OptionProblem> problem = settings.Problem()) throw InputError(source, problem->key, problem->message);
  if (chain.dof() == 0) throw InputError(source, "arm", "the arm has no joints");
  impl_->chain = std::move(chain);
  impl_->valid = std::move(valid);
  impl_->settings = std::move(settings);
  impl_->source = source;
  impl_->scratch.resize(impl_->chain.dof());
  impl_->si = MakeSpace(impl_->chain);
  Impl* impl = impl_.get();
  impl_->si->getStateSpace()->setStateSamplerAllocator([impl](const ob::StateSpace* space) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSampler>(space, static_cast<uint32_t>(Rng(impl->sampler_seed++)()));
  });
  impl_->si->setStateValidityChecker([impl](const ob::State* state) { return impl->Valid(state); });
  impl_->si->setStateValidityCheckingResolution(impl_->settings.resolution);
  impl_->si->setup();
}

JointSpacePlanner::~JointSpacePlanner() = default;

long JointSpacePlanner::validity_checks() const { return impl_->checks; }
const ArmChain& JointSpacePlanner::chain() const { return impl_->chain; }
const PlannerSettings& JointSpacePlanner::settings() const { return impl_->settings; }

bool JointSpacePlanner::SegmentValid(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  ob::State* sa = impl_->si->allocState();
  ob::State* sb = impl_->si->allocState();
  impl_->Set(sa, a);
  impl_->Set(sb, b);
  // checkMotion assumes a valid start.
  const bool valid = impl_->si->isValid(sa) && impl_->si->checkMotion(sa, sb);
  impl_->si->freeState(sa);
  impl_->si->freeState(sb);
  return valid;
}

PlanResult JointSpacePlanner::Plan(const Eigen::VectorXd& start, const Eigen::VectorXd& goal, uint64_t seed) {
  Impl& m = *impl_;
  if (!m.chain.WithinLimits(start) || !m.chain.WithinLimits(goal)) {
    throw std::invalid_argument("JointSpacePlanner::Plan: start or goal outside the arm's limits");
  }
  const long checks_before = m.checks;
  PlanResult result;
  m.sampler_seed = seed;
  ob::ScopedState<> s(m.si), g(m.si);
  m.Set(s.get(), start);
  m.Set(g.get(), goal);
  if (!m.si->isValid(s.get())) {
    result.status = PlanStatus::kInvalidStart;
  } else if (!m.si->isValid(g.get())) {
    result.status = PlanStatus::kInvalidGoal;
  } else {
    auto problem = std::make_shared<ob::ProblemDefinition>(m.si);
    problem->setStartAndGoalStates(s, g);
    const ob::PlannerPtr planner = MakePlanner(m.settings.planner, m.si, m.source);
    if (const std::optional<OptionProblem> refused = ApplyParams(*planner, m.settings)) {  // checked when built
      throw std::logic_error("planner parameter " + refused->key + ": " + refused->message);
    }
    planner->setProblemDefinition(problem);
    planner->setup();
    // The work budget decides where the solve stops; the checks are counted in this thread, by the solve itself,
    // so it stops at the same point of the same search on any machine. The clock only guards.
    const long work_end = m.checks + m.settings.work_limit;
    const ob::PlannerTerminationCondition work([&m, work_end] { return m.checks >= work_end; });
    const ob::PlannerTerminationCondition guard = ob::timedPlannerTerminationCondition(m.settings.time_limit);
    const auto t0 = std::chrono::steady_clock::now();
    const ob::PlannerStatus status = planner->solve(ob::plannerOrTerminationCondition(work, guard));
    const auto t1 = std::chrono::steady_clock::now();
    result.solve_checks = m.checks - (work_end - m.settings.work_limit);
    // The guard counts only when it, and not the budget or a solution, ended the solve.
    result.time_guard_hit = status != ob::PlannerStatus::EXACT_SOLUTION && m.checks < work_end && guard();
    result.planning_seconds = std::chrono::duration<double>(t1 - t0).count();
    if (status == ob::PlannerStatus::EXACT_SOLUTION) {
      og::PathGeometric path = *problem->getSolutionPath()->as<og::PathGeometric>();
      if (m.settings.simplify) {
        SeededSimplifier simplifier(m.si, static_cast<uint32_t>(Rng(seed ^ 0x5151ULL)()));
        // Shortcuts and vertex reduction until neither helps (at most kSimplifyRounds rounds), then close vertices
        // merged. simplifyMax's B-spline smoothing is left out: it took 7 of every 8 ms of the arm's plans
        // (BM_ArmPlanRemovals) and left the path with dozens of waypoints, each a stop of the rest-to-rest
        // trajectory (trajectory.h).
        for (int round = 0; round < kSimplifyRounds; ++round) {
          const bool shorter = simplifier.shortcutPath(path);
          const bool fewer = simplifier.reduceVertices(path);
          if (!shorter && !fewer) break;
        }
        simplifier.collapseCloseVertices(path);
      }
      result.simplify_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
      for (size_t i = 0; i < path.getStateCount(); ++i) result.waypoints.push_back(m.Get(path.getState(i)));
      result.status = PlanStatus::kSolved;
    } else {
      result.status = result.time_guard_hit ? PlanStatus::kTimeout : PlanStatus::kWorkLimit;
    }
  }
  result.validity_checks = m.checks - checks_before;
  return result;
}

std::vector<std::string> JointSpacePlanner::PlannerNames() {
  std::vector<std::string> names;
  for (const auto& [name, unused] : Planners()) names.push_back(name);
  return names;
}

std::map<std::string, std::string> JointSpacePlanner::PlannerParams(const std::string& name) {
  QuietOmpl();
  ArmChain one;
  one.joints.push_back({"q", -1.0, 1.0, 1.0, false});
  const ob::SpaceInformationPtr si = MakeSpace(one);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  std::map<std::string, std::string> params;
  MakePlanner(name, si, "planner name")->params().getParams(params);
  return params;
}

}  // namespace rummage
