// rummage posterior --prior P --observed cup=3,can=1 --samples N --seed S [--json]
#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <thread>
#include <vector>

#include "cli/command_common.h"
#include "cli/commands.h"
#include "cli/sampler_args.h"
#include "core/random.h"
#include "inference/composition_prior.h"
#include "inference/posterior_sampler.h"

namespace rummage::cli {

void RegisterPosteriorCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("posterior", "Sample the posterior composition of one container");
  struct Args {
    std::string prior, observed;
    SamplerArgs sampler;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--prior", args->prior, "Prior file (rummage prior fit)")->required();
  cmd->add_option("--observed", args->observed, "Observed objects, e.g. cup=3,can=1");
  args->sampler.AddTo(cmd, "Kept posterior samples");
  cmd->add_flag("--json", args->json, "Print JSON");
  cmd->callback([args] {
    const CompositionPrior prior = CompositionPrior::Load(args->prior);
    const Eigen::VectorXd counts = ParseObservedCounts(args->observed, prior);
    const PosteriorSampler sampler(prior, args->sampler.Options());
    Rng rng(args->sampler.seed);
    const PosteriorSamples samples = sampler.Sample(counts, rng);
    const Eigen::VectorXd mean = samples.Mean();
    // Each type's quantiles on its own thread in turn (a million samples: selections of a million values each).
    const int types = static_cast<int>(prior.num_types());
    std::vector<std::vector<double>> levels(prior.num_types());
    const int threads = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, types);
    const auto select = [&](int first) {
      for (int t = first; t < types; t += threads) levels[static_cast<size_t>(t)] = samples.Quantiles(t, {0.05, 0.5, 0.95});
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(select, t);
    select(0);
    for (std::thread& t : pool) t.join();
    nlohmann::json theta_mean = nlohmann::json::object(), quantiles = nlohmann::json::object();
    for (size_t t = 0; t < prior.num_types(); ++t) {
      theta_mean[prior.types()[t]] = mean[static_cast<int>(t)];
      quantiles[prior.types()[t]] = levels[t];
    }
    if (args->json) {
      nlohmann::json out = {{"types", prior.types()},
                            {"theta_mean", theta_mean},
                            {"theta_quantiles", quantiles},
                            {"quantile_levels", {0.05, 0.5, 0.95}},
                            {"acceptance", samples.acceptance_rate},
                            {"ess", samples.ess},
                            {"samples", samples.num_samples()},
                            {"exact_prior_draws", samples.exact_prior_draws},
                            {"seed", args->sampler.seed}};
      WriteJson(out, "-");
      return;
    }
    std::cout << fmt::format("{:<16}{:>10}{:>10}{:>10}{:>10}\n", "type", "mean", "q05", "q50", "q95");
    for (size_t t = 0; t < prior.num_types(); ++t) {
      const auto& q = quantiles[prior.types()[t]];
      std::cout << fmt::format("{:<16}{:>10.4f}{:>10.4f}{:>10.4f}{:>10.4f}\n", prior.types()[t], mean[static_cast<int>(t)],
                               q[0].get<double>(), q[1].get<double>(), q[2].get<double>());
    }
    std::cout << fmt::format("acceptance {:.3f}, effective samples {:.0f} of {}\n", samples.acceptance_rate,
                             samples.ess, samples.num_samples());
  });
}

}  // namespace rummage::cli
