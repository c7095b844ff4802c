// rummage prior fit --catalog C --training T.json -o prior.json
#include <algorithm>
#include <iostream>

#include "cli/command_common.h"
#include "cli/commands.h"
#include "core/error.h"
#include "inference/catalog.h"
#include "inference/prior_fit.h"

namespace rummage::cli {

void RegisterPriorCommand(CLI::App& app) {
  CLI::App* prior = app.add_subcommand("prior", "Composition priors");
  prior->require_subcommand(1);
  CLI::App* fit = prior->add_subcommand("fit", "Fit the logistic-normal prior to fully observed training containers");
  struct Args {
    std::string catalog, training, output = "-";
    bool json = false;
    PriorFitOptions options;
  };
  auto args = std::make_shared<Args>();
  fit->add_option("--catalog", args->catalog, "Object catalog (types in order; the last is the reference)")->required();
  fit->add_option("--training", args->training, "Training containers: JSON list of {type: count}")->required();
  fit->add_option("-o,--output", args->output, "Prior file to write ('-' prints it)");
  fit->add_option("--pseudo-count", args->options.pseudo_count, "Added to every count before normalising")
      ->capture_default_str();
  fit->add_option("--shrinkage-strength", args->options.shrinkage_strength,
                  "Covariance shrinkage weight in pseudo-containers (0 = pure maximum likelihood)")
      ->capture_default_str();
  fit->add_option("--shrinkage-variance", args->options.shrinkage_variance,
                  "Variance that shrinkage pulls each log-ratio towards")
      ->capture_default_str();
  fit->add_flag("--json", args->json, "Print a JSON summary on stdout");
  fit->callback([args] {
    if (const std::optional<OptionProblem> problem = args->options.Problem()) {
      // The flags are the suite keys with dashes (pseudo_count: --pseudo-count).
      std::string flag = problem->key;
      std::replace(flag.begin(), flag.end(), '_', '-');
      throw InputError("--" + flag, "", problem->message);
    }
    const Catalog catalog = Catalog::Load(args->catalog);
    if (catalog.size() < 2) throw InputError(args->catalog, "types", "a prior needs at least 2 object types");
    std::vector<std::string> types;
    for (const ObjectType& t : catalog.types()) types.push_back(t.name);
    const std::vector<TypeCounts> training = LoadTrainingContainers(args->training);
    const CompositionPrior fitted = FitPrior(types, training, args->options, args->training);
    nlohmann::json out = fitted.ToJson();
    out["fit"] = {{"training", args->training},
                  {"containers", training.size()},
                  {"pseudo_count", args->options.pseudo_count},
                  {"shrinkage_strength", args->options.shrinkage_strength},
                  {"shrinkage_variance", args->options.shrinkage_variance}};
    WriteJson(out, args->output);
    if (args->output != "-") {
      if (args->json) {
        std::cout << nlohmann::json{{"output", args->output}, {"types", types}, {"containers", training.size()}}.dump(2)
                  << "\n";
      } else {
        std::cout << "fitted a prior over " << types.size() << " types from " << training.size()
                  << " containers -> " << args->output << "\n";
      }
    }
  });
}

}  // namespace rummage::cli
