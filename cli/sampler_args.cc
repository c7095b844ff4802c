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
  // The flag is named from the option its message starts with.
  std::string error;
  if (!options.IsValid(&error)) {
    const std::string flag = error.rfind("num_samples", 0) == 0 ? "--samples"
                             : error.rfind("burn_in", 0) == 0   ? "--burn-in"
                             : error.rfind("thin", 0) == 0      ? "--thin"
                                                                : "posterior options";
    throw InputError(flag, "", error);
  }
  return options;
}

}  // namespace rummage::cli
