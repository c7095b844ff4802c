// Plugins that misbehave in one way each (selected by MISBEHAVIOUR at compile time), for the loader's tests: the
// program must turn every one into a clear error naming the plugin, or a trial status, never a crash.
#include <memory>
#include <stdexcept>

#include "planners/plugin.h"
#include "planners/policy.h"

namespace {

#define THROW_INT 1
#define NULL_FACTORY 2
#define DATA_SYMBOL 3
#define CHOOSE_THROWS 4
#define SHARED_NAME 5

class ThrowingPolicy final : public rummage::Policy {
 public:
  rummage::Decision Choose(rummage::SearchContext&) override { throw 42; }
};

void Register(rummage::PolicyRegistry* registry) {
#if MISBEHAVIOUR == THROW_INT
  (void)registry;
  throw 42;
#elif MISBEHAVIOUR == NULL_FACTORY
  registry->Register({"null-factory", "returns no policy", {}, [](const rummage::PolicyParams&) {
                        return std::unique_ptr<rummage::Policy>();
                      }});
#elif MISBEHAVIOUR == CHOOSE_THROWS
  registry->Register({"choose-throws", "throws from Choose", {}, [](const rummage::PolicyParams&) {
                        return std::make_unique<ThrowingPolicy>();
                      }});
#elif MISBEHAVIOUR == SHARED_NAME
  registry->Register({"shared-name", "a name another plugin may take too", {}, [](const rummage::PolicyParams&) {
                        return std::make_unique<ThrowingPolicy>();
                      }});
#else
  (void)registry;
#endif
}

const rummage::PluginInfo kInfo{RUMMAGE_PLUGIN_ABI_VERSION, "misbehaving", Register};

}  // namespace

#if MISBEHAVIOUR == DATA_SYMBOL
// The entry point's name on a data object: calling it would jump into data.
extern "C" const rummage::PluginInfo* const rummage_plugin_info = &kInfo;
#else
extern "C" const rummage::PluginInfo* rummage_plugin_info() { return &kInfo; }
#endif
