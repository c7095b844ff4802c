// The shipped kitchen catalog and the prior fitted from the shipped example containers, shared by benchmarks.
#pragma once

#include <string>

#include "inference/catalog.h"
#include "inference/prior_fit.h"

namespace rummage::bench {

inline const Catalog& KitchenCatalog() {
  static const Catalog catalog = Catalog::Load(std::string(RUMMAGE_SOURCE_DIR) + "/models/objects/catalog.json");
  return catalog;
}

inline const CompositionPrior& KitchenPrior() {
  static const CompositionPrior prior = [] {
    std::vector<std::string> types;
    for (const ObjectType& t : KitchenCatalog().types()) types.push_back(t.name);
    return FitPrior(types,
                    LoadTrainingContainers(std::string(RUMMAGE_SOURCE_DIR) + "/models/training/kitchen-example.json"),
                    PriorFitOptions{});
  }();
  return prior;
}

// A typical partly searched container: cup=3, glass=2, bowl=1 seen (T = 9).
inline Eigen::VectorXd KitchenCounts() {
  Eigen::VectorXd counts = Eigen::VectorXd::Zero(9);
  counts[0] = 3;
  counts[1] = 2;
  counts[2] = 1;
  return counts;
}

}  // namespace rummage::bench
