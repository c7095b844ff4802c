// The recorded case behind "Sim+Geom is wrong on lower shelves" (issue 25): trial 26 of mujoco-paper-shelves, the
// cup hidden at the back of container 2 (the lower shelf of the second unit), where Sim+Geom's P(cup) stays below
// 0.01 at 28 decisions: every such decision of the suite's first 60 trials. The map is right there, and so is the
// posterior: the container is a pantry (7 spice jars and 4 cereal boxes seen, no cup),
// and the generator gives a pantry's cup a Dirichlet weight of 0.055 against 6 in all. So after 11 objects without
// a cup, the next object is a cup with probability 0.055 / 17 = 0.3 %, which is what the model says. What the
// task adds, that some container hides a cup, is in the conditioned probability, and that one rises to 1 as the
// other containers are emptied.
#include <gtest/gtest.h>

#include <memory>

#include "benchmark/runner/belief_audit.h"
#include "benchmark/runner/suite.h"
#include "benchmark/runner/trial.h"
#include "env/mujoco/mujoco_world_factory.h"
#include "env/shelf_sim/shelf_world.h"
#include "planners/policies/builtin_policies.h"
#include "tests/test_helpers.h"

namespace rummage {
namespace {

TEST(BeliefAuditTest, TheLowerShelfCaseIsAPantrysRareCupNotTheMap) {
  PolicyRegistry policies;
  RegisterBuiltinPolicies(policies);
  WorldRegistry worlds;
  RegisterShelfWorld(worlds);
  RegisterMujocoWorld(worlds);
  const Suite suite = LoadSuite(testing::SourcePath("benchmark/suites/mujoco-paper-shelves.json"), policies, worlds);
  const SuiteSetup setup(suite, policies);
  const TrialKey key = TrialKey::FromIndex(suite, 26);
  std::unique_ptr<BeliefAudit> audit;
  const TrialObserverFactory observe = [&](const TrialKey&, World&, const Domain& domain) {
    audit = std::make_unique<BeliefAudit>(domain, domain.target_type);
    return std::unique_ptr<EpisodeObserver>(new ObserverList({audit.get()}));
  };
  const TrialRecord record = RunTrial(setup, key, observe);
  ASSERT_EQ(record.policy_label, "Sim+Geom");
  ASSERT_EQ(record.target, "cup");
  EXPECT_TRUE(record.found());
  ASSERT_NE(audit, nullptr);

  int low = 0, decisions = 0;
  double last_given_some = 0.0;
  for (const AuditedDecision& d : audit->decisions()) {
    ASSERT_EQ(d.targets.size(), 1u) << "decision " << d.decision;
    const HiddenTargetCells& cup = d.targets.front();
    ++decisions;
    EXPECT_EQ(cup.container, 2) << "decision " << d.decision;
    // The map: the cup's own footprint unknown up to its height, and its template fits the unobserved space.
    EXPECT_GT(cup.columns, 0u);
    EXPECT_EQ(cup.short_by_free + cup.short_by_occupied, 0u) << "decision " << d.decision;
    EXPECT_TRUE(cup.template_fits) << "decision " << d.decision;
    // The posterior: a pantry, seen without a cup. Types in the catalog's order: cup, glass, bowl, plate_stack,
    // can, spice_jar, cereal_box, detergent, pot.
    ASSERT_TRUE(cup.estimated) << "decision " << d.decision;
    ASSERT_EQ(cup.seen_counts.size(), 9u);
    EXPECT_EQ(cup.seen_counts[0], 0.0);
    EXPECT_GE(cup.seen_counts[5] + cup.seen_counts[6], 11.0);
    EXPECT_EQ(cup.true_counts[0], 1);
    EXPECT_LT(cup.theta_target, 0.05) << "decision " << d.decision;
    low += cup.p_target < 0.01;
    // Given that some container hides a cup, it is never ruled out, and it is certain once the rest are known.
    EXPECT_GE(cup.p_given_some, 0.01) << "decision " << d.decision;
    last_given_some = cup.p_given_some;
  }
  EXPECT_GE(low, 20) << "the case no longer shows the rare cup: this test would check nothing";
  EXPECT_GE(decisions, 20);
  EXPECT_GT(last_given_some, 0.99);
}

}  // namespace
}  // namespace rummage
