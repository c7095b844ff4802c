#include "cli/sampler_args.h"

#include <string>

#include "core/error.h"

namespace rummage::cli {

void SamplerArgs::AddTo(CLI::App* cmd, const char* samples_help) {
  cmd->add_option("--samples", samples, samples_help)->capture_default_str();
  cmd->add_option("--burn-in", burn_in, "Discarded chain steps")->capture_default_str();
  cmd->add_option("--thin", thin, "Chain steps per kept sample")->capture_default_str();
  cmd->add_option("--seed", seed, "Random seed")->capture_default_str();
}

PosteriorOptions SamplerArgs::Options() const {
  PosteriorOptions options;
  options.num_samples = samples;
  options.burn_in = burn_in;
  options.thin = thin;
  if (const std::optional<OptionProblem> problem = options.Problem()) {
    // The flags that set these fields; the proposal's are not flags.
    const std::string flag = problem->key == "num_samples" ? "--samples"
                             : problem->key == "burn_in"   ? "--burn-in"
                             : problem->key == "thin"      ? "--thin"
                                                           : "posterior options";
    throw InputError(flag, "", problem->message);
  }
  return options;
}

}  // namespace rummage::cli
