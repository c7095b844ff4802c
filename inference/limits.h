// Limits shared by the loaders of the inference core's files (docs/formats.md, "Limits").
#pragma once

#include <cstddef>

namespace rummage {

// Object types in a catalog or a prior: the prior's covariance is types x types, and its fit and sampler cost grow
// with its cube.
constexpr size_t kMaxObjectTypes = 200;

}  // namespace rummage
