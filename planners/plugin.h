// The plugin ABI: a shared library adds search policies by exporting one C function,
//
//   extern "C" const rummage::PluginInfo* rummage_plugin_info();
//
// returning a static PluginInfo whose abi_version is RUMMAGE_PLUGIN_ABI_VERSION as seen by the plugin's compiler.
// Rummage refuses a plugin built against another ABI version. Build plugins against the installed package:
// find_package(rummage) and link rummage::planners (see planners/plugin_example/).
#pragma once

#include <string>

#include "planners/policy_registry.h"

// Bump whenever Policy, SearchContext, PolicyRegistry or anything they expose changes layout or meaning.
// 2: Choose returns a Decision (explicit give-up, P(target in c) with it); Predictions() is gone; the World has
//    Reset and a typed StepInfo; SearchContext has a planning budget and the refusals since the last step.
// 3: Observation and StepInfo gained fields and SearchBelief lost a method (after 2 without a bump); EpisodeStatus
//    starts with kNotRun (every other value moved up one); enums' name tables (core/enum_names.h); RenderingInfo
//    and WorldFactory::Rendering.
// 4: the options structs plugins see (PosteriorOptions, ContainerGeometry, EpisodeOptions) report Problem() as an
//    OptionProblem (core/option_problem.h) instead of IsValid(std::string*).
// 5: InputError::problem(); Registry's unknown-name hint; DomainWorld::SearcherMayAskToRemove and kUnaskable (an
//    unseen object's removal costs infinity); the refusal of an unseen id is not_seen whether it exists or not.
//    PosteriorSamples::Quantiles (several levels by selection).
// 8: ProbabilityGivenSomeTarget and ProbabilityOfSomeTarget (planners/policy.h) beside ProbabilityOfTheOneTarget.
// The number is tied to the installed headers: tests/planners/plugin_abi_test.cc fails until planners/plugin_abi.txt records
// this version with the headers' hash.
#define RUMMAGE_PLUGIN_ABI_VERSION 9

namespace rummage {

struct PluginInfo {
  int abi_version;
  const char* name;
  void (*register_policies)(PolicyRegistry* registry);
};

// dlopen()s the library and registers its policies. Throws InputError(path, ...) if it cannot be loaded, lacks
// the entry point, was built for another ABI version, or registers a name that is taken.
void LoadPolicyPlugin(const std::string& path, PolicyRegistry& registry);

}  // namespace rummage

#define RUMMAGE_PLUGIN_ENTRY_POINT "rummage_plugin_info"
