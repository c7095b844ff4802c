// The sampler flags `posterior` and `query` share (--samples, --burn-in, --thin, --seed), checked by
// PosteriorOptions::Problem (the one place their bounds are written), with errors naming the flag.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>

#include "inference/posterior_sampler.h"

namespace rummage::cli {

struct SamplerArgs {
  int samples = 1000, burn_in = 100, thin = 1;
  uint64_t seed = 1;

  // samples_help says what one kept sample is to this command.
  void AddTo(CLI::App* cmd, const char* samples_help);
  PosteriorOptions Options() const;  // throws InputError("--samples" / "--burn-in" / "--thin", ...)
};

}  // namespace rummage::cli
