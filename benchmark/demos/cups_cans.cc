#include "benchmark/demos/cups_cans.h"

#include <fmt/format.h>

#include "inference/container_belief.h"

namespace rummage {
namespace {

// Interior 40 x 24 cm holds exactly 5 x 3 cups of 8 x 8 cm; 12 cm high, cups are 10 cm.
constexpr double kCup = 0.08;
constexpr int kColumns = 5, kRows = 3;
constexpr int kCapacity = kColumns * kRows;

}  // namespace

Catalog CupsCansCatalog() {
  return Catalog::FromJson(nlohmann::json::parse(R"({"types": [
    {"name": "cup", "shape": "cylinder", "size": [0.08, 0.08, 0.10], "color": [0.85, 0.15, 0.15]},
    {"name": "can", "shape": "cylinder", "size": [0.08, 0.08, 0.10], "color": [0.1, 0.1, 0.1]},
    {"name": "book", "shape": "box", "size": [0.16, 0.04, 0.11], "color": [0.2, 0.3, 0.8]},
    {"name": "towel", "shape": "box", "size": [0.20, 0.16, 0.06], "color": [0.9, 0.8, 0.3]}]})"),
                           "<cups-cans catalog>");
}

std::vector<TypeCounts> CupsCansTraining(int containers, Rng& rng) {
  std::vector<TypeCounts> training;
  for (int c = 0; c < containers; ++c) {
    TypeCounts counts;
    if (c % 2 == 0) {  // cups and cans together, in similar numbers
      const double cups = 3.0 + static_cast<double>(rng.Below(5));
      counts["cup"] = cups;
      counts["can"] = std::max(1.0, cups + static_cast<double>(rng.Below(3)) - 1.0);
      counts["book"] = static_cast<double>(rng.Below(2));
      counts["towel"] = static_cast<double>(rng.Below(2));
    } else {  // neither
      counts["cup"] = counts["can"] = 0.0;
      counts["book"] = 1.0 + static_cast<double>(rng.Below(4));
      counts["towel"] = 1.0 + static_cast<double>(rng.Below(4));
    }
    training.push_back(counts);
  }
  return training;
}

std::vector<CupsCansRow> RunCupsCansDemo(const CupsCansOptions& options) {
  const Catalog catalog = CupsCansCatalog();
  std::vector<std::string> types;
  for (const ObjectType& t : catalog.types()) types.push_back(t.name);
  const int cup = 0, can = 1;
  std::vector<CupsCansRow> rows;
  for (size_t s = 0; s < options.strengths.size(); ++s) {
    const auto& strength = options.strengths[s];
    Rng rng(options.seed + 1000 * s);
    const CompositionPrior prior =
        FitPrior(types, CupsCansTraining(strength.training_containers, rng), PriorFitOptions{}, strength.name);
    PosteriorOptions posterior;
    posterior.num_samples = options.samples;
    ContainerGeometry geometry{"cups-container", {kColumns * kCup, kRows * kCup, 0.12}, 0.01};
    ContainerBelief belief(prior, TemplateSizes(prior, catalog, strength.name), geometry, posterior);
    for (int revealed = 0; revealed <= kCapacity; ++revealed) {
      if (revealed > 0) {
        // Cups come into view front row first, left to right: its cell becomes occupied and the gap above it free.
        const int k = revealed - 1;
        const double x = (k % kColumns) * kCup, y = (k / kColumns) * kCup;
        belief.AddObserved(cup);
        belief.MarkOccupied(Box3{{x, y, 0.0}, {x + kCup, y + kCup, 0.10}});
        belief.MarkFree(Box3{{x, y, 0.10}, {x + kCup, y + kCup, 0.12}});
      }
      const ContentsEstimate& estimate = belief.Estimate(rng);
      rows.push_back({strength.name, strength.training_containers, revealed, estimate.theta_mean[cup],
                      estimate.theta_mean[can], estimate.p_in[cup], estimate.p_in[can], estimate.expected_hidden});
    }
  }
  return rows;
}

std::string CupsCansCsv(const std::vector<CupsCansRow>& rows) {
  std::string csv = "prior,training_containers,revealed_cups,theta_cup,theta_can,p_cup,p_can,expected_hidden\n";
  for (const CupsCansRow& r : rows) {
    csv += fmt::format("{},{},{},{:.6f},{:.6f},{:.6f},{:.6f},{:.4f}\n", r.prior, r.training_containers, r.revealed,
                       r.theta_cup, r.theta_can, r.p_cup, r.p_can, r.expected_hidden);
  }
  return csv;
}

}  // namespace rummage
