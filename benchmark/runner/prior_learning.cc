#include "benchmark/runner/prior_learning.h"

#include <algorithm>

namespace rummage {

std::vector<int> FullyKnownContainers(SearchBelief& belief) {
  std::vector<int> known;
  for (int c = 0; c < belief.num_containers(); ++c) {
    if (!belief.container(c).Packing().has_unknown()) known.push_back(c);
  }
  return known;
}

TypeCounts SeenCounts(SearchBelief& belief, int c, const Catalog& catalog) {
  const Eigen::VectorXd& counts = belief.container(c).counts();
  TypeCounts seen;
  for (Eigen::Index t = 0; t < counts.size(); ++t) {
    if (counts[t] > 0) seen[catalog.type(static_cast<size_t>(t)).name] = counts[t];
  }
  return seen;
}

std::vector<TypeCounts> LearntContainers(SearchBelief& belief, const std::vector<int>& known_at_start,
                                         const TrialRecord& record, const Catalog& catalog) {
  std::vector<int> chosen;
  for (int c : FullyKnownContainers(belief)) {
    if (std::find(known_at_start.begin(), known_at_start.end(), c) == known_at_start.end()) chosen.push_back(c);
  }
  if (record.found() && !record.episode.removals.empty()) {
    const int found_in = record.episode.removals.back().container;
    if (std::find(chosen.begin(), chosen.end(), found_in) == chosen.end()) chosen.push_back(found_in);
  }
  std::vector<TypeCounts> learnt;
  for (int c : chosen) {
    TypeCounts seen = SeenCounts(belief, c, catalog);
    if (!seen.empty()) learnt.push_back(std::move(seen));
  }
  return learnt;
}

int SequenceOfDomain(const Suite& suite, int domain) { return domain / suite.domains_per_sequence(); }

std::vector<size_t> SequenceTrials(const Suite& suite, int sequence, int policy) {
  std::vector<size_t> trials;
  const int first = sequence * suite.domains_per_sequence();
  for (int d = first; d < first + suite.domains_per_sequence(); ++d) {
    for (size_t t = 0; t < suite.targets.size(); ++t) {
      trials.push_back(TrialKey{d, static_cast<int>(t), policy}.Index(suite));
    }
  }
  return trials;
}

LearningSequence::LearningSequence(const SuiteSetup& setup, int policy)
    : setup_(setup),
      policy_(policy),
      training_(setup.TrainingContainers(setup.suite.policies[static_cast<size_t>(policy)].training_containers)) {}

void LearningSequence::Learn(const TrialRecord& record) {
  training_.insert(training_.end(), record.learnt_containers.begin(), record.learnt_containers.end());
}

CompositionPrior LearningSequence::Fit() const {
  return setup_.Fit(training_, setup_.suite.path + " (learning sequence of policy '" +
                                   setup_.suite.policies[static_cast<size_t>(policy_)].label + "')");
}

}  // namespace rummage
