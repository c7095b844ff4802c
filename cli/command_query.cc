// rummage query --catalog C --prior P --container box.json --observed ... --samples N --seed S [--json]
#include <fmt/format.h>

#include <iostream>

#include "cli/command_common.h"
#include "cli/commands.h"
#include "cli/sampler_args.h"
#include "core/random.h"
#include "inference/catalog.h"
#include "inference/container.h"
#include "inference/container_belief.h"

namespace rummage::cli {

void RegisterQueryCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("query", "P(type in the unobserved space of a container), by Algorithm 1");
  struct Args {
    std::string catalog, prior, container, observed;
    SamplerArgs sampler;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--catalog", args->catalog, "Object catalog (template sizes)")->required();
  cmd->add_option("--prior", args->prior, "Prior file")->required();
  cmd->add_option("--container", args->container, "Container file (interior, optional known space)")->required();
  cmd->add_option("--observed", args->observed, "Objects already seen in the container, e.g. cup=3,can=1");
  args->sampler.AddTo(cmd, "Posterior samples = packed configurations");
  cmd->add_flag("--json", args->json, "Print JSON");
  cmd->callback([args] {
    const Catalog catalog = Catalog::Load(args->catalog);
    const CompositionPrior prior = CompositionPrior::Load(args->prior);
    const ContainerDescription container = ContainerDescription::Load(args->container);
    const Eigen::VectorXd counts = ParseObservedCounts(args->observed, prior);
    const PosteriorOptions options = args->sampler.Options();
    ContainerBelief belief(prior, TemplateSizes(prior, catalog, args->prior), container.geometry, options);
    for (Eigen::Index t = 0; t < counts.size(); ++t) {
      if (counts[t] > 0) belief.AddObserved(static_cast<int>(t), counts[t]);
    }
    for (const Box3& box : container.known_free) belief.MarkFree(box);
    for (const Box3& box : container.known_occupied) belief.MarkOccupied(box);
    Rng rng(args->sampler.seed);
    const ContentsEstimate& estimate = belief.Estimate(rng);
    const PosteriorSamples& posterior = belief.Posterior(rng);  // cached: the samples the estimate used
    nlohmann::json p_in = nlohmann::json::object(), theta_mean = nlohmann::json::object();
    for (size_t t = 0; t < prior.num_types(); ++t) {
      p_in[prior.types()[t]] = estimate.p_in[t];
      theta_mean[prior.types()[t]] = estimate.theta_mean[t];
    }
    if (args->json) {
      WriteJson({{"container", container.geometry.name},
                 {"types", prior.types()},
                 {"p_in", p_in},
                 {"theta_mean", theta_mean},
                 {"expected_hidden", estimate.expected_hidden},
                 {"samples", estimate.num_samples},
                 {"acceptance", posterior.acceptance_rate},
                 {"ess", posterior.ess},
                 {"unknown_cells", belief.space().ToGrid().CountUnknown()},
                 {"seed", args->sampler.seed}},
                "-");
      return;
    }
    std::cout << fmt::format("container {}: expected hidden objects {:.2f}\n", container.geometry.name,
                             estimate.expected_hidden);
    std::cout << fmt::format("{:<16}{:>12}{:>12}\n", "type", "P(in c)", "theta mean");
    for (size_t t = 0; t < prior.num_types(); ++t) {
      std::cout << fmt::format("{:<16}{:>12.4f}{:>12.4f}\n", prior.types()[t], estimate.p_in[t], estimate.theta_mean[t]);
    }
  });
}

}  // namespace rummage::cli
