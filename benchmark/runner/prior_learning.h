// A prior that learns while it searches (suite "prior_learning", docs/formats.md). A learning suite splits its
// domains into K sequences of equal length, in order. For each (sequence, policy) the trials run one after another,
// domain by domain and target by target; a policy whose prior learns online refits it before every trial to its
// generated training containers plus every container that earlier trials of the sequence left fully known, in the
// order they were learnt. A refit is a batch fit on that list (the fit is cheap and exact, so nothing is updated
// incrementally), and the list is read back from the trials' records, so a resumed sequence fits what an
// uninterrupted one would. Each (sequence, policy) is one unit of work, and shards deal out whole sequences.
//
// What a trial teaches (LearntContainers): the containers it made fully known, and the one where it found the target,
// with what it saw there. Both are biased samples, and that is part of what the suite measures: a search stops when
// the target shows, so the containers it empties are ones without a target, and the one with the target is seen
// only in part. Without the found container everything learnt would be target-free (docs/tiers.md has the numbers).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "benchmark/runner/suite.h"
#include "benchmark/runner/trial.h"
#include "benchmark/runner/trial_record.h"
#include "inference/catalog.h"
#include "inference/prior_fit.h"
#include "planners/search_belief.h"

namespace rummage {

// The containers whose contents the searcher knows entirely: no cell of their map is unknown, so the objects seen
// there (taken out or not) are all there is; in container order. (Asking whether any catalog type still fits in
// the unknown cells is not enough: templates are rounded up to whole cells, and a test found a spice jar hidden in
// a gap where none fitted.)
std::vector<int> FullyKnownContainers(SearchBelief& belief);
// What the searcher has seen in container c, by type name.
TypeCounts SeenCounts(SearchBelief& belief, int c, const Catalog& catalog);
// What a finished trial teaches its sequence: the seen counts of every container fully known at its end but not at
// its start (known_at_start: FullyKnownContainers after the first looks; the task hides the target from those, so
// a container in full view from the start never holds one and would teach that targets are rarer than they are),
// then, if it found the target, those of the container of its last removal (where the target showed) unless it is
// among them already. Containers with nothing seen are left out.
std::vector<TypeCounts> LearntContainers(SearchBelief& belief, const std::vector<int>& known_at_start,
                                         const TrialRecord& record, const Catalog& catalog);

// Which learning sequence holds a domain of a learning suite, and the trials of one (sequence, policy), in the
// order they run.
int SequenceOfDomain(const Suite& suite, int domain);
std::vector<size_t> SequenceTrials(const Suite& suite, int sequence, int policy);

// The training containers of one (sequence, policy) so far: the policy's generated ones, then what each trial of
// the sequence left fully known.
class LearningSequence {
 public:
  LearningSequence(const SuiteSetup& setup, int policy);
  void Learn(const TrialRecord& record);  // the trial's learnt_containers, in order
  // The prior the next trial searches with: a batch fit to training().
  CompositionPrior Fit() const;
  const std::vector<TypeCounts>& training() const { return training_; }

 private:
  const SuiteSetup& setup_;
  int policy_;
  std::vector<TypeCounts> training_;
};

}  // namespace rummage
