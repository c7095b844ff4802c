// Pieces the built-in policies share: candidate containers, the object to take out of a container, the model's
// per-container scores, and what a removal is predicted to reveal.
#pragma once

#include <vector>

#include "planners/policy.h"

namespace rummage {

// Containers with at least one object that can be taken out now.
std::vector<int> ContainersWithRemovableObjects(const SearchContext& context);
// Containers still worth searching without spatial reasoning ("non-empty" in the paper's sense): some space is
// still unobserved (something could hide there) and an object can be taken out to look into it.
std::vector<int> NonEmptyContainers(SearchContext& context);

// The removable object of container c whose front face is largest (it uncovers most), ties to the lower id.
// -1 if there is none.
int LargestFrontObject(const SearchContext& context, int container);

// Index among candidates of the highest score; ties broken uniformly at random with the trial's generator.
int ArgmaxWithRandomTies(const std::vector<double>& scores, Rng& rng);

// Per container: posterior mean theta of the target type ("Sim") and Algorithm 1's P(target in c) ("Sim+Geom").
std::vector<double> TargetTheta(SearchContext& context);
// keep_configurations: also keep the packed configurations (PredictReveal needs them), so that probabilities and
// reveal predictions come from the same Algorithm-1 draws.
std::vector<double> TargetProbability(SearchContext& context, bool keep_configurations = false);

// What taking object `object` out of its container would reveal, estimated over Algorithm 1's packed
// configurations of that container (samples of the hidden contents with positions) and the occlusion model.
struct RevealPrediction {
  double p_reveal = 0.0;        // P(a target becomes visible)
  double p_hidden_after = 0.0;  // P(a target is in the container and still hidden afterwards)
};
RevealPrediction PredictReveal(SearchContext& context, int object);

// Entropy (nats) of whether a target hides in a container with presence probability p. The model treats
// containers as independent, so the entropy of the target's location is the sum of these over containers and a
// removal in container c changes only c's term.
double PresenceEntropy(double p);

}  // namespace rummage
