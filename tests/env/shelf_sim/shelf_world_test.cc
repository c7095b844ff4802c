#include "env/shelf_sim/shelf_world.h"

#include <gtest/gtest.h>

#include <cmath>

#include <limits>

#include <algorithm>

#include "env/kitchen_domains.h"
#include "env/search_task.h"
#include "tests/test_helpers.h"

namespace rummage {
namespace {

using testing::SeenIds;

using testing::KitchenCatalog;
using testing::KitchenPrior;
const auto Type = testing::KitchenType;

// One 40 x 30 x 30 cm container: a detergent carton at the front left, a cup right behind it, a bowl at the back
// right.
Domain HandMadeDomain() {
  Domain d;
  d.containers.push_back(ContainerGeometry{"c", {0.40, 0.30, 0.30}, 0.02});
  d.objects.push_back({Type("detergent"), 0, Box3{{0.02, 0.02, 0.0}, {0.12, 0.09, 0.24}}});  // 0: front
  d.objects.push_back({Type("cup"), 0, Box3{{0.03, 0.15, 0.0}, {0.11, 0.23, 0.10}}});   // 1: behind the carton
  d.objects.push_back({Type("bowl"), 0, Box3{{0.20, 0.12, 0.0}, {0.36, 0.28, 0.08}}});  // 2: visible
  d.target_type = Type("cup");
  return d;
}

TEST(ShelfWorldTest, AnObjectDirectlyBehindAnotherIsNotSeenUntilTheFrontOneIsRemoved) {
  const Domain domain = HandMadeDomain();
  ShelfWorld world(domain, ShelfWorldOptions{});
  const StepResult look = world.Step(Action::Look(0));
  ASSERT_TRUE(look.ok);
  EXPECT_EQ(SeenIds(look.observation), (std::vector<int>{0, 2}));
  EXPECT_FALSE(world.IsSeen(1));
  const SearchTask task(domain.target_type, &domain);
  EXPECT_FALSE(task.Reports(look.observation));
  EXPECT_EQ(look.info.visible_objects, 2);
  const StepResult removal = world.Step(Action::Remove(0));
  ASSERT_TRUE(removal.ok) << removal.info.refusal_text;
  EXPECT_EQ(removal.cost, 1.0);
  EXPECT_EQ(SeenIds(removal.observation), (std::vector<int>{1}));
  EXPECT_TRUE(task.Reports(removal.observation));  // the cup is the target
  EXPECT_TRUE(task.ReportsRealTarget(removal.observation));
}

TEST(ShelfWorldTest, FreeSpaceStopsAtTheFirstObjectAndSpaceBehindStaysUnknown) {
  const Domain domain = HandMadeDomain();
  ShelfWorld world(domain, ShelfWorldOptions{});
  const StepResult look = world.Step(Action::Look(0));
  for (const FreeSpaceSighting& f : look.observation.free_space) {
    for (const DomainObject& o : domain.objects) {
      EXPECT_FALSE(f.box.Overlaps(o.box)) << "free space overlaps an object";
    }
    // Nothing behind the carton (x in [0.02, 0.12)) may be reported free.
    if (f.box.min[0] >= 0.02 && f.box.max[0] <= 0.12) {
      EXPECT_LE(f.box.max[1], 0.02 + 1e-9);
    }
  }
  // Columns with no object at all (x in [0.12, 0.20)) are free to the back wall.
  bool back_wall = false;
  for (const FreeSpaceSighting& f : look.observation.free_space) {
    back_wall |= f.box.min[0] >= 0.12 && f.box.max[0] <= 0.20 && std::abs(f.box.max[1] - 0.30) < 1e-9;
  }
  EXPECT_TRUE(back_wall);
  // Looking again reports nothing new.
  const StepResult again = world.Step(Action::Look(0));
  EXPECT_TRUE(again.observation.objects.empty());
  EXPECT_TRUE(again.observation.free_space.empty());
}

TEST(ShelfWorldTest, RemovalPreconditionsAreErrorsNotCrashes) {
  const Domain domain = HandMadeDomain();
  ShelfWorld world(domain, ShelfWorldOptions{});
  EXPECT_EQ(world.Step(Action::Remove(1)).info.refusal, Refusal::kNotSeen);
  EXPECT_NE(world.Step(Action::Remove(1)).info.refusal_text.find("not been seen"), std::string::npos);
  world.Step(Action::Look(0));
  EXPECT_EQ(world.RemovableObjects(0), (std::vector<int>{0, 2}));
  // An id past the last object is refused as an existing unseen one is, in the same words: refusals reveal no
  // hidden id. Their costs are alike too.
  const StepResult hidden = world.Step(Action::Remove(1)), absent = world.Step(Action::Remove(7));
  EXPECT_EQ(absent.info.refusal, Refusal::kNotSeen);
  EXPECT_EQ(hidden.info.refusal_text, "remove: object 1 has not been seen");
  EXPECT_EQ(absent.info.refusal_text, "remove: object 7 has not been seen");
  EXPECT_EQ(world.ActionCost(Action::Remove(1)), world.ActionCost(Action::Remove(7)));
  EXPECT_EQ(world.ActionCost(Action::Remove(1)), std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isfinite(world.ActionCost(Action::Remove(0))));
  EXPECT_EQ(world.Step(Action::Remove(-1)).info.refusal, Refusal::kNoSuchObject);
  EXPECT_NE(world.Step(Action::Remove(-1)).info.refusal_text.find("object -1 does not exist"), std::string::npos);
  EXPECT_EQ(world.Step(Action::Look(3)).info.refusal, Refusal::kNoSuchContainer);
  ASSERT_TRUE(world.Step(Action::Remove(0)).ok);
  const StepResult twice = world.Step(Action::Remove(0));
  EXPECT_FALSE(twice.ok);
  EXPECT_EQ(twice.info.refusal, Refusal::kAlreadyRemoved);
  EXPECT_EQ(twice.info.refusal_text, "remove: object 0 was already removed");
  EXPECT_EQ(world.ActionCost(Action::Remove(0)), std::numeric_limits<double>::infinity());
}

// What the searcher may ask to remove is judged on what it has seen: an unseen object in front does not take a seen
// one off the list (that would tell the policy something hides there), but the world still refuses the removal.
TEST(DomainTest, RemovableObjectsRevealNoUnseenBlocker) {
  Domain d = HandMadeDomain();
  d.objects.push_back({Type("detergent"), 0, Box3{{0.18, 0.0, 0.0}, {0.25, 0.10, 0.24}}});  // 3: in front of the bowl
  const std::vector<bool> removed(d.objects.size(), false);
  std::vector<bool> seen = {true, false, true, false};
  EXPECT_EQ(d.RemovableObjects(0, seen, removed), (std::vector<int>{0, 2}));
  std::string why;
  EXPECT_EQ(d.RemovalRefusal(2, seen, removed, &why), Refusal::kBlocked);
  EXPECT_NE(why.find("in front"), std::string::npos);
  seen[3] = true;  // once the detergent is seen, the bowl is off the list
  EXPECT_EQ(d.RemovableObjects(0, seen, removed), (std::vector<int>{0, 3}));
}

TEST(ShelfWorldTest, AVisibleObjectWithAnotherInFrontCannotBeRemoved) {
  Domain d = HandMadeDomain();
  // A tall narrow box in front of the bowl's left edge: the bowl is still seen past it but cannot be pulled out.
  d.objects.push_back({Type("detergent"), 0, Box3{{0.18, 0.0, 0.0}, {0.25, 0.10, 0.24}}});
  ShelfWorld world(d, ShelfWorldOptions{});
  world.Step(Action::Look(0));
  ASSERT_TRUE(world.IsSeen(2));
  const StepResult blocked = world.Step(Action::Remove(2));
  EXPECT_FALSE(blocked.ok);
  EXPECT_EQ(blocked.info.refusal, Refusal::kBlocked);
  EXPECT_NE(blocked.info.refusal_text.find("in front"), std::string::npos);
  ASSERT_TRUE(world.Step(Action::Remove(3)).ok);
  EXPECT_TRUE(world.Step(Action::Remove(2)).ok);
}

TEST(ShelfWorldTest, VolumeCostModelChargesBigObjectsMore) {
  const Domain domain = HandMadeDomain();
  ShelfWorldOptions options;
  options.cost_model = CostModel::kVolume;
  ShelfWorld world(domain, options);
  world.Step(Action::Look(0));
  EXPECT_LT(world.ActionCost(Action::Remove(0)), world.ActionCost(Action::Remove(2)));
  EXPECT_DOUBLE_EQ(world.Step(Action::Remove(0)).cost, 0.5 + 50.0 * domain.objects[0].box.Volume());
}

TEST(KitchenDomainsTest, SameSeedSameDomainOtherSeedOtherDomain) {
  const KitchenDomainGenerator generator(KitchenCatalog(), KitchenDomainOptions{}, "test");
  const int pot = Type("pot");
  const auto a = generator.Generate(5, 17, pot).ToJson(KitchenCatalog());
  const auto b = generator.Generate(5, 17, pot).ToJson(KitchenCatalog());
  EXPECT_EQ(a, b);
  EXPECT_NE(a, generator.Generate(5, 18, pot).ToJson(KitchenCatalog()));
  EXPECT_NE(a, generator.Generate(6, 17, pot).ToJson(KitchenCatalog()));
}

TEST(KitchenDomainsTest, EveryDomainIsValidWithAHiddenTarget) {
  const KitchenDomainGenerator generator(KitchenCatalog(), KitchenDomainOptions{}, "test");
  for (const char* target : {"cup", "pot"}) {
    for (uint64_t i = 0; i < 60; ++i) {
      const Domain domain = generator.Generate(2013, i, Type(target));
      ASSERT_EQ(domain.containers.size(), 10u);
      domain.Validate(KitchenCatalog(), "generated");  // throws on overlap, outside, floating, no target
      ShelfWorld world(domain, ShelfWorldOptions{});
      for (int c = 0; c < world.num_containers(); ++c) {
        for (const ObjectSighting& s : world.Step(Action::Look(c)).observation.objects) {
          ASSERT_NE(s.type, domain.target_type) << target << " visible at the start of domain " << i;
        }
      }
      // And it round-trips through the domain file format.
      const Domain again = Domain::FromJson(domain.ToJson(KitchenCatalog()), KitchenCatalog(), "json");
      EXPECT_EQ(again.ToJson(KitchenCatalog()), domain.ToJson(KitchenCatalog()));
    }
  }
}

TEST(KitchenDomainsTest, TrainingContainersAreDeterministicAndNonEmpty) {
  const KitchenDomainGenerator generator(KitchenCatalog(), KitchenDomainOptions{}, "test");
  const auto a = generator.TrainingContainers(3, 9), b = generator.TrainingContainers(3, 9);
  ASSERT_EQ(a.size(), 9u);
  EXPECT_EQ(a, b);
  for (const auto& counts : a) EXPECT_FALSE(counts.empty());
}

TEST(DomainTest, BadDomainFilesNameTheField) {
  const Catalog& catalog = KitchenCatalog();
  const auto parse = [&](const std::string& text) { Domain::FromJson(nlohmann::json::parse(text), catalog, "d.json"); };
  const char* containers = R"("containers": [{"name": "c", "interior": [0.4, 0.3, 0.3]}])";
  // A domain text with this target and these objects (a JSON array's inside) in the one container above.
  const auto domain = [&](const char* target, const std::string& objects) {
    return std::string(R"({"target": ")") + target + "\", " + containers + R"(, "objects": [)" + objects + "]}";
  };
  testing::ExpectInputError(
      [&] { parse(domain("cup", R"({"type": "cup", "container": 0, "box": [0.35, 0, 0, 0.43, 0.08, 0.1]})")); },
      {"d.json", "objects[0].box", "sticks out"});
  testing::ExpectInputError(
      [&] { parse(domain("cup", R"({"type": "cup", "container": 0, "box": [0, 0, 0, 0.15, 0.08, 0.1]})")); },
      {"d.json", "objects[0].box", "a 0.150 x 0.080 x 0.100 m box for a 'cup'"});
  // A turned box is fine: a cereal box with its width along the depth.
  parse(domain("cereal_box", R"({"type": "cereal_box", "container": 0, "box": [0, 0, 0, 0.07, 0.19, 0.27]})"));
  testing::ExpectInputError(
      [&] { parse(domain("cup", R"({"type": "cup", "container": 0, "box": [0, 0, 0, 0.08, 0.08, 0.1]}, {"type": "can", "container": 0, "box": [0.05, 0.05, 0, 0.12, 0.12, 0.11]})")); },
      {"d.json", "objects[1].box", "overlaps objects[0]"});
  testing::ExpectInputError(
      [&] { parse(domain("cup", R"({"type": "unicorn", "container": 0, "box": [0, 0, 0, 0.08, 0.08, 0.1]})")); },
      {"d.json", "objects[0].type", "unknown object type"});
  testing::ExpectInputError(
      [&] { parse(domain("pot", R"({"type": "cup", "container": 0, "box": [0, 0, 0, 0.08, 0.08, 0.1]})")); },
      {"d.json", "target", "no object of the target type"});
  testing::ExpectInputError(
      [&] { parse(domain("cup", R"({"type": "cup", "container": 4, "box": [0, 0, 0, 0.08, 0.08, 0.1]})")); },
      {"d.json", "objects[0].container", "no such container"});
  testing::ExpectInputError(
      [&] { parse(domain("cup", R"({"type": "cup", "container": 0, "box": [0, 0, 0.05, 0.08, 0.08, 0.15]})")); },
      {"d.json", "objects[0].box", "not on the floor"});
}

}  // namespace
}  // namespace rummage

namespace rummage {
namespace {

// Over random domains: with miss_rate m, a first look leaves about m of the objects in view unseen (each one counted
// in missed_detections), and looking again finds them; with confusion_rate 1, every reported type is another one
// than the truth and stays so; the same seed gives the same looks; rates 0 are the perfect world.
TEST(ShelfWorldNoiseTest, MissesAndConfusionsComeAtTheirRatesAndAsSeeded) {
  const Catalog& catalog = KitchenCatalog();
  const KitchenDomainGenerator generator(catalog, KitchenDomainOptions{}, "test");
  ShelfWorldOptions noisy;
  noisy.miss_rate = 0.3;
  const int types = static_cast<int>(catalog.size());
  int in_view = 0, missed = 0, found_again = 0;
  for (uint64_t d = 0; d < 40; ++d) {
    const Domain domain = generator.Generate(5, d, Type("cup"));
    ShelfWorld world(domain, noisy, types), perfect(domain, ShelfWorldOptions{}, types);
    world.Reset(d);
    for (int c = 0; c < world.num_containers(); ++c) {
      const int truly = static_cast<int>(world.ObjectsInView(c).size());
      const StepResult look = world.Step(Action::Look(c));
      EXPECT_EQ(SeenIds(perfect.Step(Action::Look(c)).observation).size(), static_cast<size_t>(truly));
      EXPECT_EQ(static_cast<int>(look.observation.objects.size()) + look.info.missed_detections, truly);
      EXPECT_EQ(look.info.visible_objects, truly);
      in_view += truly;
      missed += look.info.missed_detections;
      // Looks until nothing is missed: each finds what the last missed, and no object twice.
      for (int k = 0; k < 50 && world.Step(Action::Look(c)).info.missed_detections > 0; ++k) {
      }
      for (int id : world.ObjectsInView(c)) found_again += world.IsSeen(id) ? 1 : 0;
    }
  }
  const double rate = static_cast<double>(missed) / in_view;
  EXPECT_NEAR(rate, 0.3, 0.06) << missed << " of " << in_view;
  EXPECT_EQ(found_again, in_view);

  // The same seed, the same looks; another seed, other misses.
  const Domain crowded = generator.Generate(5, 1, Type("cup"));
  const auto first_looks = [&](uint64_t seed) {
    ShelfWorld w(crowded, noisy, types);
    w.Reset(seed);
    std::vector<std::vector<int>> seen;
    for (int c = 0; c < w.num_containers(); ++c) seen.push_back(SeenIds(w.Step(Action::Look(c)).observation));
    return seen;
  };
  EXPECT_EQ(first_looks(7), first_looks(7));
  EXPECT_NE(first_looks(7), first_looks(8));

  ShelfWorldOptions confused;
  confused.confusion_rate = 1.0;
  const Domain domain = generator.Generate(5, 0, Type("cup"));
  ShelfWorld world(domain, confused, types);
  for (int c = 0; c < world.num_containers(); ++c) {
    for (const ObjectSighting& o : world.Step(Action::Look(c)).observation.objects) {
      EXPECT_NE(o.type, domain.objects[static_cast<size_t>(o.object)].type);
      EXPECT_GE(o.type, 0);
      EXPECT_LT(o.type, types);
    }
  }
}

}  // namespace
}  // namespace rummage
