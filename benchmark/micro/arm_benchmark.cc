// The PR2 arm's planning, on generated kitchen domains with the cupboards at counter height (floor_height 1.0):
//  - every cupboard emptied front to back by the scripted removal, each of its removals planned for the arms first
//    (IK, straight approach, lift, retreat and the OMPL path from the tucked arm, either arm): the share planned,
//    overall and of the objects free in front at the start, and the median and 90th percentile of the whole
//    removal plan and of its OMPL motion alone;
//  - the arm's collision check (set the arm, kinematics, mj_collision, filter), focused as planning does and of the
//    whole scene, vs a bare mj_collision of the same scene.
//  - one OMPL path of the arm from the tucked arm to a fixed reachable configuration (tracked: scripts/bench_track.py).
// RUMMAGE_ARM_DEBUG=1 in the environment prints every removal that could not be planned, with the cupboard's size,
// what is still in it and why (stderr).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "benchmark/micro/kitchen_fixture.h"
#include "core/random.h"
#include "env/kitchen_domains.h"
#include "env/mujoco/egl_context.h"
#include "env/mujoco/manipulation/arm_manipulator.h"
#include "env/mujoco/mujoco_world.h"

namespace rummage::bench {
namespace {

const ObjectLibrary& Objects() {
  static const ObjectLibrary objects = ObjectLibrary::Load(KitchenCatalog(), "catalog.json");
  return objects;
}

MujocoWorldOptions CounterPr2() {
  MujocoWorldOptions options;
  options.floor_height = 1.0;
  options.robot_urdf = RUMMAGE_SOURCE_DIR "/models/robots/pr2/pr2.urdf";
  options.robot_extras = RUMMAGE_SOURCE_DIR "/models/robots/pr2/pr2_mjcf.json";
  return options;
}

ArmOptions Arm(const std::string& side = "r") {
  ArmOptions options;
  options.urdf = RUMMAGE_SOURCE_DIR "/models/robots/pr2/pr2.urdf";
  options.side = side;
  return options;
}

double Quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  return values[static_cast<size_t>(q * static_cast<double>(values.size() - 1) + 0.5)];
}

// RUMMAGE_ARM_DEBUG: an unplanned removal, with the cupboard's size and what is still in it (stderr).
void PrintRefusal(const Domain& domain, const MujocoWorld& world, int k, int c, int o, const RemovalPlan& plan) {
  const auto& in = domain.containers[static_cast<size_t>(c)].interior;
  std::fprintf(stderr, "domain %d object %d (%s) in cupboard %d (%.2f x %.2f x %.2f): %s\n", k, o,
               KitchenCatalog().type(static_cast<size_t>(domain.objects[static_cast<size_t>(o)].type)).name.c_str(), c,
               in[0], in[1], in[2], plan.why.c_str());
  for (size_t j = 0; j < domain.objects.size(); ++j) {
    if (domain.objects[j].container != c || world.IsRemoved(static_cast<int>(j))) continue;
    const Box3 b = world.CurrentBox(static_cast<int>(j));
    std::fprintf(stderr, "  %s object %zu: x %.3f-%.3f, y %.3f-%.3f, height %.3f\n",
                 static_cast<int>(j) == o ? "*" : " ", j, b.min[0], b.max[0], b.min[1], b.max[1], b.max[2]);
  }
}

// One iteration empties every cupboard of `domains` domains (4 cupboards each; 4 domains in about 5 minutes, 12 for a
// larger sample in about 16: --benchmark_filter=BM_ArmPlanRemovals/12) front to back with the scripted
// removal, and before each scripted removal plans the arms' removal of the same object in the same scene: the
// share planned is the share of the scripted strategy's removals that the arms can also do. Each round plans every
// object that nothing blocks, then slides them all out (the world looks again after each, seeing what was behind).
void BM_ArmPlanRemovals(benchmark::State& state) {
  static const std::unique_ptr<EglContext> egl = EglContext::Create();
  const int domains = static_cast<int>(state.range(0));
  const KitchenDomainGenerator generator(KitchenCatalog(), KitchenDomainOptions{}, "bench");
  std::vector<double> removal_ms, motion_ms, solve_ms, simplify_ms, solve_checks;
  int planned = 0, attempted = 0, front_planned = 0, front_attempted = 0;
  for (auto _ : state) {
    removal_ms.clear();
    motion_ms.clear();
    solve_ms.clear();
    simplify_ms.clear();
    solve_checks.clear();
    planned = attempted = front_planned = front_attempted = 0;
    for (int k = 0; k < domains; ++k) {
      state.PauseTiming();
      const Domain domain = generator.Generate(static_cast<uint64_t>(k), 4, static_cast<int>(*KitchenCatalog().Find("cup")));
      MujocoWorld world(domain, KitchenCatalog(), Objects(), CounterPr2());
      // Both arms, as the world plans: the right first, the left where the right has no plan.
      ArmManipulator right(world.model(), Arm("r")), left(world.model(), Arm("l"));
      state.ResumeTiming();
      for (int c = 0; c < 4; ++c) {
        const auto& in = domain.containers[static_cast<size_t>(c)].interior;
        state.PauseTiming();
        world.Step(Action::Look(c));
        state.ResumeTiming();
        for (int round = 0;; ++round) {
          const std::vector<int> free = world.RemovableObjects(c);
          if (free.empty()) break;
          for (int o : free) {
            const Box3 box = world.CurrentBox(o);  // where it stands now, the cupboard's frame
            const int body = mj_name2id(world.model(), mjOBJ_BODY, ("object_" + std::to_string(o)).c_str());
            double planning = 0.0;
            const RemovalPlan plan = PlanRemovalWithFirstArm({&right, &left}, world.data(), body, box,
                                                             world.container_frame(c), in, 1, &planning);
            ++attempted;
            front_attempted += round == 0;
            removal_ms.push_back(1000.0 * planning);
            if (!plan.ok()) {
              if (std::getenv("RUMMAGE_ARM_DEBUG")) PrintRefusal(domain, world, k, c, o, plan);
              continue;
            }
            ++planned;
            front_planned += round == 0;
            // The motion alone, planned again from the tucked arm to the same pregrasp.
            const auto t0 = std::chrono::steady_clock::now();
            ArmManipulator& arm = plan.side == "l" ? left : right;
            const PlanResult path = arm.PlanPath(world.data(), plan.stand, arm.home(), plan.to_pregrasp.back(), 1);
            motion_ms.push_back(1000.0 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
            solve_ms.push_back(1000.0 * path.planning_seconds);  // of which OMPL's solve
            simplify_ms.push_back(1000.0 * path.simplify_seconds);  // and the simplification
            solve_checks.push_back(static_cast<double>(path.solve_checks));  // the work the budget counts
          }
          state.PauseTiming();
          for (int o : free) world.Step(Action::Remove(o));
          state.ResumeTiming();
        }
      }
    }
  }
  state.counters["removals"] = attempted;
  state.counters["planned_share"] = attempted > 0 ? static_cast<double>(planned) / attempted : 0.0;
  state.counters["front_removals"] = front_attempted;
  state.counters["front_planned_share"] = front_attempted > 0 ? static_cast<double>(front_planned) / front_attempted : 0.0;
  state.counters["removal_median_ms"] = Quantile(removal_ms, 0.5);
  state.counters["removal_p90_ms"] = Quantile(removal_ms, 0.9);
  state.counters["motion_median_ms"] = Quantile(motion_ms, 0.5);
  state.counters["motion_p90_ms"] = Quantile(motion_ms, 0.9);
  state.counters["solve_median_ms"] = Quantile(solve_ms, 0.5);
  state.counters["simplify_median_ms"] = Quantile(simplify_ms, 0.5);
  // What the work budget (PlannerSettings::work_limit) must leave room for: the solves' validity checks.
  state.counters["solve_checks_median"] = Quantile(solve_checks, 0.5);
  state.counters["solve_checks_p90"] = Quantile(solve_checks, 0.9);
  state.counters["solve_checks_max"] = Quantile(solve_checks, 1.0);
}
BENCHMARK(BM_ArmPlanRemovals)->Arg(4)->Arg(12)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

struct CheckScene {
  CheckScene() : egl(EglContext::Create()) {
    const KitchenDomainGenerator generator(KitchenCatalog(), KitchenDomainOptions{}, "bench");
    domain = generator.Generate(0, 4, static_cast<int>(*KitchenCatalog().Find("cup")));
    world = std::make_unique<MujocoWorld>(domain, KitchenCatalog(), Objects(), CounterPr2());
    arm = std::make_unique<ArmManipulator>(world->model(), Arm());
    arm->checker().SyncScene(world->data());
    const Eigen::Vector3d lo = world->ContainerOrigin(0);
    arm->SetStand(arm->checker().data(), {lo.x() + 0.1, lo.y() - 0.45, M_PI / 2, 0.33});
  }
  std::unique_ptr<EglContext> egl;
  Domain domain;
  std::unique_ptr<MujocoWorld> world;
  std::unique_ptr<ArmManipulator> arm;
};

CheckScene& Scene() {
  static CheckScene scene;
  return scene;
}

// Arg 1: focused as planning does (what the arm cannot reach from the stand left out); 0: the whole scene.
void BM_ArmCollisionCheck(benchmark::State& state) {
  ArmManipulator& arm = *Scene().arm;
  arm.checker().Focus(state.range(0) ? 0.0 : INFINITY);
  Rng rng(1);
  const ArmChain& chain = arm.arm().chain;
  std::vector<Eigen::VectorXd> qs;
  for (int k = 0; k < 256; ++k) {
    Eigen::VectorXd q(chain.dof());
    for (int i = 0; i < chain.dof(); ++i) q[i] = chain.joints[static_cast<size_t>(i)].lower + rng.Uniform() * (chain.joints[static_cast<size_t>(i)].upper - chain.joints[static_cast<size_t>(i)].lower);
    qs.push_back(q);
  }
  size_t k = 0, valid = 0;
  for (auto _ : state) valid += arm.checker().Valid(qs[k++ % qs.size()]);
  state.SetItemsProcessed(state.iterations());
  state.counters["valid_share"] = static_cast<double>(valid) / static_cast<double>(state.iterations());
  state.counters["geoms_left_out"] = arm.checker().focused_out();
  state.counters["geoms"] = arm.checker().model()->ngeom;
  state.counters["reach_m"] = arm.checker().reach();
}
BENCHMARK(BM_ArmCollisionCheck)->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

// One OMPL path for the arm (RRTConnect, simplified) in the kitchen scene, from the tucked arm to a fixed
// collision-free configuration that a path reaches: what every removal plans twice. Seeds 1, 2, ... in turn, so
// every repetition plans the same paths.
void BM_ArmPlanPath(benchmark::State& state) {
  ArmManipulator& arm = *Scene().arm;
  const MujocoWorld& world = *Scene().world;
  const Eigen::Vector3d lo = world.ContainerOrigin(0);
  const StandPose stand{lo.x() + 0.1, lo.y() - 0.45, M_PI / 2, 0.33};
  arm.PlanPath(world.data(), stand, arm.home(), arm.home(), 0);  // the checker as PlanPath leaves it
  const ArmChain& chain = arm.arm().chain;
  Rng rng(3);
  Eigen::VectorXd goal;
  for (int tries = 0; tries < 1000 && goal.size() == 0; ++tries) {
    Eigen::VectorXd q(chain.dof());
    for (int i = 0; i < chain.dof(); ++i) {
      const ArmJoint& joint = chain.joints[static_cast<size_t>(i)];
      q[i] = joint.lower + rng.Uniform() * (joint.upper - joint.lower);
    }
    if (arm.checker().Valid(q) && arm.PlanPath(world.data(), stand, arm.home(), q, 1).ok()) goal = q;
  }
  if (goal.size() == 0) {
    state.SkipWithError("no reachable collision-free configuration in 1000 tries");
    return;
  }
  uint64_t seed = 1;
  int solved = 0;
  long checks = 0;
  for (auto _ : state) {
    const PlanResult path = arm.PlanPath(world.data(), stand, arm.home(), goal, seed++);
    solved += path.ok();
    checks += path.validity_checks;
  }
  state.counters["solved_share"] = static_cast<double>(solved) / static_cast<double>(state.iterations());
  state.counters["checks_per_path"] = static_cast<double>(checks) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_ArmPlanPath)->Unit(benchmark::kMillisecond)->UseRealTime();

// The baseline: mj_collision of the world's own scene as compiled (poses computed once), nothing set or filtered.
void BM_BareMjCollision(benchmark::State& state) {
  const mjModel* m = Scene().world->model();
  MjDataPtr d(mj_makeData(m));
  std::copy(Scene().world->data()->qpos, Scene().world->data()->qpos + m->nq, d->qpos);
  mj_kinematics(m, d.get());
  for (auto _ : state) mj_collision(m, d.get());
  state.SetItemsProcessed(state.iterations());
  state.counters["contacts"] = d->ncon;
}
BENCHMARK(BM_BareMjCollision)->Unit(benchmark::kMicrosecond);

// mj_kinematics + mj_collision, the least a check of a new configuration must do.
void BM_BareKinematicsAndCollision(benchmark::State& state) {
  const mjModel* m = Scene().world->model();
  MjDataPtr d(mj_makeData(m));
  std::copy(Scene().world->data()->qpos, Scene().world->data()->qpos + m->nq, d->qpos);
  for (auto _ : state) {
    mj_kinematics(m, d.get());
    mj_collision(m, d.get());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BareKinematicsAndCollision)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace rummage::bench
