// Name -> world kind, as policies have their registry: a suite names its world and gives it an options block; the
// kind validates the block into its typed options and returns a factory that builds worlds on domains. The runner
// and the suite hold only the factory and never name a concrete world. Built-in kinds are registered explicitly
// (RegisterShelfWorld in env/shelf_sim, RegisterMujocoWorld in env/mujoco), so a program that runs only shelf
// suites need not link MuJoCo.
#pragma once

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/json_io.h"
#include "core/registry.h"
#include "env/cost_model.h"
#include "env/domain.h"
#include "env/world.h"
#include "inference/catalog.h"

namespace rummage {

// What renders a world's views: for logs, context.json and --require-gpu (the EGL context, env/mujoco/egl_context.h).
struct RenderingInfo {
  std::string platform;   // "device" or "surfaceless" ("caller's context" for one this code did not make)
  int device = -1;        // index in EGL's device list on the device platform, else -1
  std::string selection;  // why this device (egl_device.h)
  std::string vendor, renderer;  // GL_VENDOR, GL_RENDERER, e.g. "Mesa", "llvmpipe (LLVM 15.0.6, 256 bits)"
  bool software = false;  // a software rasteriser renders
  nlohmann::json ToJson() const;
};

// What a suite gives a world kind to configure itself from.
struct WorldConfig {
  std::string suite_path;            // for errors and for paths relative to the suite file
  const nlohmann::json* options = nullptr;  // the suite's block named after the world (e.g. "mujoco"); nullptr if absent
  CostModel cost_model = CostModel::kUnit;
  const Catalog* catalog = nullptr;
  std::string catalog_path;          // the catalog file, for assets named relative to it
};

// A world kind with validated, typed options. Create is called from several threads at once.
class WorldFactory {
 public:
  virtual ~WorldFactory() = default;
  virtual const std::string& name() const = 0;
  // A world on the domain (which must outlive it), already Reset(0). Throws InputError on a domain the world
  // cannot build.
  virtual std::unique_ptr<World> Create(const Domain& domain) const = 0;
  // A world for ObjectsInView alone, never stepped (the suites' hidden-target check): it must see what Create's
  // sees, and may be cheaper to build.
  virtual std::unique_ptr<World> CreateForViewing(const Domain& domain) const { return Create(domain); }
  // The text of any further files the results depend on (assets, robot), for the suite hash; "" if none.
  virtual std::string DependencyText() const { return ""; }
  // For the run's context.json: the options in force, renderer, versions.
  virtual nlohmann::json Describe() const = 0;
  // What renders this kind's worlds on the calling thread; nullopt for a world that does not render.
  virtual std::optional<RenderingInfo> Rendering() const { return std::nullopt; }
};

struct WorldInfo {
  std::string name;
  std::string description;
  // Validates config (throws InputError naming the suite file and field) and returns the factory.
  std::function<std::unique_ptr<WorldFactory>(const WorldConfig&)> configure;
};

class WorldRegistry {
 public:
  // Throws InputError(origin, name, ...) on an empty name, no configure function or a duplicate name.
  void Register(WorldInfo info, const std::string& origin = "built-in");
  const WorldInfo* Find(const std::string& name) const { return worlds_.Find(name); }
  // Throws InputError(source, field, "unknown world ... (known: ...)").
  const WorldInfo& Require(const std::string& name, const std::string& source, const std::string& field) const {
    return worlds_.Require(name, source, field);
  }
  const std::vector<WorldInfo>& worlds() const { return worlds_.entries(); }

 private:
  Registry<WorldInfo> worlds_{"world"};
};

}  // namespace rummage
