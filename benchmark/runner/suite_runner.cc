#include "benchmark/runner/suite_runner.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <exception>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include <Eigen/Core>
#include <ceres/version.h>
#include <fmt/format.h>

#include "benchmark/runner/prior_learning.h"
#include "benchmark/runner/progress_bar.h"
#include "benchmark/runner/results_store.h"
#include "benchmark/runner/trial.h"
#include "core/error.h"
#include "core/version.h"

#include "core/git_revision.h"  // RUMMAGE_GIT_REVISION, generated at every build (benchmark/CMakeLists.txt)

namespace rummage {
namespace {

std::atomic<bool> g_stop_requested{false};

extern "C" void RequestStop(int) { g_stop_requested.store(true); }

// Installs SIGINT/SIGTERM handlers for the run and restores the previous ones afterwards.
class StopSignals {
 public:
  StopSignals() {
    g_stop_requested.store(false);
    struct sigaction action {};
    action.sa_handler = RequestStop;
    sigemptyset(&action.sa_mask);
    ::sigaction(SIGINT, &action, &previous_int_);
    ::sigaction(SIGTERM, &action, &previous_term_);
  }
  ~StopSignals() {
    ::sigaction(SIGINT, &previous_int_, nullptr);
    ::sigaction(SIGTERM, &previous_term_, nullptr);
  }

 private:
  struct sigaction previous_int_ {}, previous_term_ {};
};

}  // namespace

nlohmann::json RunContext(const Suite& suite, int threads) {
  char host[256] = {};
  ::gethostname(host, sizeof(host) - 1);
  nlohmann::json context = {{"suite", suite.json},
          {"task_id", suite.id},
          {"suite_path", suite.path},
          {"suite_hash", suite.Hash()},
          {"trials_hash", suite.TrialsHash()},
          {"world_hash", suite.WorldHash()},
          {"catalog", suite.catalog.ToJson()},
          {"containers", [&] {
             nlohmann::json names = nlohmann::json::array();
             const KitchenDomainGenerator generator(suite.catalog, suite.generator, suite.path);
             for (const auto& c : generator.containers()) names.push_back(c.name);
             return names;
           }()},
          {"seed", suite.seed},
          {"trials_total", suite.num_trials()},
          {"git_revision", RUMMAGE_GIT_REVISION},
          {"host", host},
          {"threads", threads},
          {"world", suite.world->Describe()},
          {"record_schema_version", TrialRecord::kSchemaVersion},
          {"versions",
           {{"rummage", RUMMAGE_VERSION},
            {"eigen", fmt::format("{}.{}.{}", EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION)},
            {"ceres", CERES_VERSION_STRING},
            {"octomap", RUMMAGE_OCTOMAP_VERSION},
            {"nlohmann_json", fmt::format("{}.{}.{}", NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR,
                                          NLOHMANN_JSON_VERSION_PATCH)},
            {"compiler", __VERSION__}}}};
  if (suite.Learns()) {
    // How shards and the merge cut the suite (benchmark/runner/shards.h), and what the report's learning curve spans.
    context["learning"] = {{"sequences", suite.learning_sequences}, {"domains_per_sequence", suite.domains_per_sequence()}};
  }
  return context;
}

std::optional<OptionProblem> RunOptions::Problem() const {
  if (output_dir.empty()) return OptionProblem{"output_dir", "an output directory is required"};
  if (threads < 0 || threads > kMaxThreads) {
    return OptionProblem{"threads", "threads must be in [0, " + std::to_string(kMaxThreads) + "] (0 = all cores)"};
  }
  return std::nullopt;
}

namespace {

// Says what renders the suite's world, and refuses software rendering under --require-gpu.
void CheckRendering(const Suite& suite, const RunOptions& options) {
  const std::optional<RenderingInfo> r = suite.world->Rendering();
  if (!r) {
    if (options.require_gpu) {
      std::cerr << fmt::format("{}: the {} world does not render; --require-gpu has nothing to check\n", suite.name,
                               suite.world->name());
    }
    return;
  }
  std::cerr << fmt::format("{}: rendering on {} {} (EGL {}; {})\n", suite.name, r->vendor, r->renderer, r->platform,
                           r->selection);
  if (options.require_gpu && r->software) {
    throw InputError("--require-gpu", "", "rendering is in software (" + r->renderer + "; " + r->selection + ")");
  }
}

// The trials this run (or shard) holds and those of them still to run, as units that one thread runs in order: whole
// (domain, target) groups, so a group's policies run one after another on one thread and share its world
// (TrialWorldCache); or, in a learning suite, whole (sequence, policy) chains, whose completed trials must be a
// prefix (each refits its prior to what the ones before it learnt). At most options.stop_after trials are planned.
struct PendingWork {
  size_t total = 0, already_done = 0;
  size_t filmed_done = 0;  // trials options.filmed selects that are already done: no video will be made of them
  std::vector<size_t> trials;                     // pending trial indices, a unit's in the order they run
  std::vector<std::pair<size_t, size_t>> groups;  // [first, last) ranges of `trials`
  // Per group of a learning suite: the policy and the chain's trials already done, in order (what it learnt).
  std::vector<int> group_policy;
  std::vector<std::vector<size_t>> group_done;
};

// The units of the suite (or of options.shard): each a list of trial indices in the order they run.
std::vector<std::vector<size_t>> Units(const Suite& suite, const RunOptions& options) {
  const ShardUnits units{suite.policies.size(), suite.targets.size(),
                         suite.Learns() ? static_cast<size_t>(suite.domains_per_sequence()) : 0};
  std::vector<std::vector<size_t>> out;
  if (suite.Learns()) {
    for (int k = 0; k < suite.learning_sequences; ++k) {
      for (int p = 0; p < static_cast<int>(suite.policies.size()); ++p) {
        std::vector<size_t> chain = SequenceTrials(suite, k, p);
        if (!options.shard || options.shard->Holds(chain.front(), units)) out.push_back(std::move(chain));
      }
    }
    return out;
  }
  for (size_t i = 0; i < suite.num_trials(); ++i) {
    if (options.shard && !options.shard->Holds(i, units)) continue;
    if (out.empty() || out.back().front() / suite.policies.size() != i / suite.policies.size()) out.emplace_back();
    out.back().push_back(i);
  }
  return out;
}

PendingWork PlanPending(const Suite& suite, const RunOptions& options, const ResultsStore& store,
                        const std::string& trials_path) {
  PendingWork work;
  size_t planned = 0;
  const size_t limit = options.stop_after > 0 ? options.stop_after : SIZE_MAX;
  for (const std::vector<size_t>& unit : Units(suite, options)) {
    std::vector<size_t> done, pending;
    for (size_t i : unit) {
      work.total += 1;
      if (!store.completed().count(i)) {
        pending.push_back(i);
        continue;
      }
      if (options.filmed && options.filmed->Contains(i)) ++work.filmed_done;
      if (suite.Learns() && !pending.empty()) {
        throw InputError(trials_path, "trial " + std::to_string(i),
                         fmt::format("learning sequence {} of policy '{}' has run trial {} but not trial {} before "
                                     "it; a sequence runs in order (use a new results directory)",
                                     SequenceOfDomain(suite, TrialKey::FromIndex(suite, i).domain),
                                     suite.policies[i % suite.policies.size()].label, i, pending.front()));
      }
      done.push_back(i);
    }
    work.already_done += done.size();
    if (pending.empty() || planned >= limit) continue;
    pending.resize(std::min(pending.size(), limit - planned));
    planned += pending.size();
    work.groups.push_back({work.trials.size(), work.trials.size() + pending.size()});
    work.trials.insert(work.trials.end(), pending.begin(), pending.end());
    work.group_policy.push_back(static_cast<int>(unit.front() % suite.policies.size()));
    work.group_done.push_back(std::move(done));
  }
  return work;
}

// Runs the planned groups on `threads` threads, appending each record as it is made, until done or a stop is
// requested (a signal, or the first trial that throws: its exception is rethrown once every thread has stopped).
// Returns how many trials ran; *outcomes gets how each ended.
size_t RunWorkerPool(const SuiteSetup& setup, const PendingWork& work, const RunOptions& options, int threads,
                     ResultsStore& store, const std::map<size_t, TrialRecord>& earlier, ProgressBar* bar,
                     TrialOutcomes* outcomes) {
  std::atomic<size_t> next{0}, ran{0};
  std::exception_ptr failure;
  std::mutex failure_mutex, outcomes_mutex;
  auto worker = [&] {
    TrialWorldCache cache;
    while (!g_stop_requested.load()) {
      const size_t group = next.fetch_add(1);
      if (group >= work.groups.size()) return;
      // A learning chain's online prior: refitted before each trial to what the chain has learnt so far.
      std::optional<LearningSequence> learning;
      const int policy = work.group_policy.empty() ? -1 : work.group_policy[group];
      if (policy >= 0 && setup.suite.policies[static_cast<size_t>(policy)].learning == PriorLearning::kOnline) {
        learning.emplace(setup, policy);
        for (size_t t : work.group_done[group]) learning->Learn(earlier.at(t));
      }
      for (size_t slot = work.groups[group].first; slot < work.groups[group].second && !g_stop_requested.load(); ++slot) {
        try {
          const TrialKey key = TrialKey::FromIndex(setup.suite, work.trials[slot]);
          std::optional<CompositionPrior> refitted;
          TrialPrior prior;
          if (learning) {
            refitted.emplace(learning->Fit());
            prior = {&*refitted, static_cast<int>(learning->training().size()), true};
          }
          const TrialRecord record = RunTrial(setup, key, options.observe, &cache, learning ? &prior : nullptr);
          if (learning) learning->Learn(record);
          store.Append(record.ToJson());
          std::lock_guard<std::mutex> lock(outcomes_mutex);
          outcomes->Add(record);
        } catch (...) {
          std::lock_guard<std::mutex> lock(failure_mutex);
          if (!failure) failure = std::current_exception();
          g_stop_requested.store(true);
          return;
        }
        ran.fetch_add(1);
        if (bar != nullptr) bar->Advance();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  store.Sync();
  if (bar != nullptr) bar->Finish();
  if (failure) std::rethrow_exception(failure);
  return ran.load();
}

}  // namespace

RunSummary RunSuite(const Suite& suite, const PolicyRegistry& registry, const RunOptions& options) {
  ThrowIfProblem(options.Problem(), "run options");
  const auto start = std::chrono::steady_clock::now();
  const int threads = options.threads > 0 ? options.threads
                                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  // The prior is fitted (and so validated) before the results directory is touched.
  const SuiteSetup setup(suite, registry);
  nlohmann::json context = RunContext(suite, threads);
  CheckRendering(suite, options);
  if (options.shard) {
    context["shard"] = {{"index", options.shard->index}, {"count", options.shard->count}};
    const int existing = ShardCount(options.output_dir);
    if (existing != 0 && existing != options.shard->count) {
      throw InputError(options.output_dir, "", fmt::format("holds the shards of a {}-way split, not {}; use another "
                                                           "directory", existing, options.shard->count));
    }
  }
  ResultsStore store(options.shard ? options.shard->Dir(options.output_dir) : options.output_dir, context, suite.Hash());
  const std::string results_dir = options.shard ? options.shard->Dir(options.output_dir) : options.output_dir;
  const PendingWork work = PlanPending(suite, options, store, ResultsStore::TrialsPath(results_dir));
  // What the learning chains learnt before this run: their completed trials' records.
  std::map<size_t, TrialRecord> earlier;
  if (suite.Learns() && work.already_done > 0) {
    TrialRecordsFile file = ReadTrialRecords(ResultsStore::TrialsPath(results_dir), suite.num_trials());
    for (TrialRecord& r : file.records) earlier.emplace(r.trial, std::move(r));
  }
  RunSummary summary;
  summary.total = work.total;
  summary.already_done = work.already_done;
  summary.filmed_already_done = work.filmed_done;
  StopSignals signals;
  std::unique_ptr<ProgressBar> bar;
  if (options.progress) bar = std::make_unique<ProgressBar>(suite.name, summary.total, summary.already_done);
  summary.ran = RunWorkerPool(setup, work, options, threads, store, earlier, bar.get(), &summary.outcomes);
  summary.interrupted = g_stop_requested.load() && summary.already_done + summary.ran < summary.total;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace rummage
