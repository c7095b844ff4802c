// The runner reads what renders as a typed struct (WorldFactory::Rendering), never the world's description text.
#include "benchmark/runner/suite_runner.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <string>

#include "benchmark/runner/suite.h"
#include "env/shelf_sim/shelf_world.h"
#include "planners/policy_registry.h"
#include "tests/test_helpers.h"

namespace rummage {
namespace {

// Wraps a world kind and claims a renderer: the runner must go by the claim's struct, whatever Describe() says.
class ClaimedRendering final : public WorldFactory {
 public:
  ClaimedRendering(std::shared_ptr<const WorldFactory> inner, bool software) : inner_(std::move(inner)) {
    claim_.vendor = "Claimed";
    claim_.renderer = software ? "softpipe" : "hardware GPU";
    claim_.platform = "device";
    claim_.selection = "the test's claim";
    claim_.software = software;
  }
  const std::string& name() const override { return inner_->name(); }
  std::unique_ptr<World> Create(const Domain& domain) const override { return inner_->Create(domain); }
  nlohmann::json Describe() const override {
    nlohmann::json described = inner_->Describe();
    described["rendering"] = {{"software", !claim_.software}};  // the opposite: text the runner must not read
    return described;
  }
  std::optional<RenderingInfo> Rendering() const override { return claim_; }

 private:
  std::shared_ptr<const WorldFactory> inner_;
  RenderingInfo claim_;
};

TEST(TypedRenderingTest, RequireGpuReadsTheFactorysRenderingStruct) {
  PolicyRegistry policies;
  RegisterBuiltinPolicies(policies);
  WorldRegistry worlds;
  RegisterShelfWorld(worlds);
  const std::string path = testing::WriteTempFile("typed_rendering.json", R"({"name": "typed-rendering",
    "world": "shelf", "catalog": ")" + testing::SourcePath("models/objects/catalog.json") + R"(",
    "generator": {"name": "kitchen", "containers": 4}, "policies": [{"name": "systematic"}],
    "targets": [{"type": "cup"}], "trials": 1, "seed": 3})");
  const Suite shelf = LoadSuite(path, policies, worlds);
  EXPECT_FALSE(shelf.world->Rendering().has_value());  // the shelf world renders nothing

  RunOptions options;
  options.progress = false;
  options.require_gpu = true;
  Suite software = shelf;
  software.world = std::make_shared<ClaimedRendering>(shelf.world, true);
  options.output_dir = (std::filesystem::path(path).parent_path() / "typed-rendering-software").string();
  std::filesystem::remove_all(options.output_dir);
  testing::ExpectInputError([&] { RunSuite(software, policies, options); },
                            {"--require-gpu", "rendering is in software (softpipe; the test's claim)"});
  EXPECT_FALSE(std::filesystem::exists(options.output_dir)) << "refused after writing";

  Suite hardware = shelf;
  hardware.world = std::make_shared<ClaimedRendering>(shelf.world, false);
  options.output_dir = (std::filesystem::path(path).parent_path() / "typed-rendering-hardware").string();
  std::filesystem::remove_all(options.output_dir);
  const RunSummary summary = RunSuite(hardware, policies, options);
  EXPECT_EQ(summary.ran, 1u);
}

}  // namespace
}  // namespace rummage
