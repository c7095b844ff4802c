// The paper's Section III-C demonstration (Fig. 2): cups and cans co-occur in training; a container whose capacity
// is exactly 15 cups holds 15 cups, revealed one at a time; how do theta and P(type in c) for cups and cans evolve
// under weak, moderate and strong priors (training sets of increasing size)?
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/random.h"
#include "inference/catalog.h"
#include "inference/prior_fit.h"

namespace rummage {

struct CupsCansOptions {
  uint64_t seed = 7;
  int samples = 2000;  // posterior samples (= packed configurations) per step
  struct Strength {
    std::string name;
    int training_containers;
  };
  std::vector<Strength> strengths = {{"weak", 3}, {"moderate", 12}, {"strong", 60}};
};

struct CupsCansRow {
  std::string prior;
  int training_containers = 0;
  int revealed = 0;  // cups seen so far
  double theta_cup = 0, theta_can = 0, p_cup = 0, p_can = 0;
  double expected_hidden = 0;
};

// Four types: cup and can (same size), book and towel (unrelated; towel is the reference).
Catalog CupsCansCatalog();
// Training containers: half hold cups and cans in similar numbers, half hold neither (books and towels instead).
std::vector<TypeCounts> CupsCansTraining(int containers, Rng& rng);
// Rows for every strength and every reveal 0..15.
std::vector<CupsCansRow> RunCupsCansDemo(const CupsCansOptions& options);
std::string CupsCansCsv(const std::vector<CupsCansRow>& rows);

}  // namespace rummage
