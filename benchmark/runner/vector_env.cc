#include "benchmark/runner/vector_env.h"

#include <exception>
#include <stdexcept>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "core/error.h"

namespace rummage {

// One thread that runs the jobs it is given, one at a time, until it is destroyed.
class VectorTrialEnv::Worker {
 public:
  Worker() : thread_([this] { Loop(); }) {}
  ~Worker() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  void Post(std::function<void()> job) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      job_ = std::move(job);
      finished_ = false;
    }
    wake_.notify_all();
  }
  void Wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return finished_; });
  }

 private:
  void Loop() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (true) {
      wake_.wait(lock, [&] { return stop_ || job_ != nullptr; });
      if (job_ == nullptr) return;  // stopping, nothing left to run
      std::function<void()> job = std::move(job_);
      job_ = nullptr;
      lock.unlock();
      job();  // catches its own exceptions (ForEach)
      lock.lock();
      finished_ = true;
      done_.notify_all();
    }
  }
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::function<void()> job_;
  bool finished_ = true, stop_ = false;
  std::thread thread_;
};

VectorTrialEnv::VectorTrialEnv(const Suite& suite, const PolicyRegistry& registry, int n) {
  if (n < 1 || n > 256) throw InputError("VectorEnv", "n", "n must be in [1, 256], not " + std::to_string(n));
  for (int i = 0; i < n; ++i) workers_.push_back(std::make_unique<Worker>());
  envs_.resize(static_cast<size_t>(n));
  ForEach([&](size_t i) { envs_[i] = std::make_unique<TrialEnv>(suite, registry, std::nullopt); });
}

VectorTrialEnv::~VectorTrialEnv() {
  try {
    ForEach([&](size_t i) { envs_[i].reset(); });  // each world freed on the thread that made it
  } catch (...) {  // a destructor does not throw; the worlds are gone either way
  }
}

void VectorTrialEnv::ForEach(const std::function<void(size_t)>& job) {
  std::vector<std::exception_ptr> errors(workers_.size());
  for (size_t i = 0; i < workers_.size(); ++i) {
    workers_[i]->Post([&, i] {
      try {
        job(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    });
  }
  for (const std::unique_ptr<Worker>& worker : workers_) worker->Wait();
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

namespace {

// Starts trial `first` or, if its first looks already end it (a noisy detector's false report, a diverged
// simulation), the next trial `stride` on that does not, so that a vector step always finds a running episode.
void ResetToRunning(TrialEnv& env, int first, int stride) {
  const int size = static_cast<int>(env.eval_set().size());
  for (int k = 0; k < size; ++k) {
    env.ResetTo(static_cast<int>((static_cast<long long>(first) + static_cast<long long>(k) * stride) % size));
    if (!env.done()) return;
  }
  throw std::logic_error("every trial of the evaluation set ends at its first looks");
}

}  // namespace

void VectorTrialEnv::Reset(std::optional<uint64_t> seed) {
  ForEach([&](size_t i) {
    TrialEnv& env = *envs_[i];
    const uint64_t size = env.eval_set().size();
    ResetToRunning(env, static_cast<int>(((seed ? *seed : 0) + i) % size), static_cast<int>(envs_.size()));
  });
}

VectorTrialEnv::Stepped VectorTrialEnv::Step(const std::vector<int>& actions) {
  if (actions.size() != envs_.size()) {
    throw std::invalid_argument("step needs one action per environment: " + std::to_string(envs_.size()) + ", not " +
                                std::to_string(actions.size()));
  }
  for (size_t i = 0; i < envs_.size(); ++i) {
    envs_[i]->ActionAt(actions[i]);  // throws for one outside the space
    if (!envs_[i]->started() || envs_[i]->done()) {
      throw std::logic_error("environment " + std::to_string(i) + " has no running episode: reset first");
    }
  }
  Stepped out;
  out.results.resize(envs_.size());
  out.final.resize(envs_.size());
  out.final_results.resize(envs_.size());
  ForEach([&](size_t i) {
    TrialEnv& env = *envs_[i];
    out.results[i] = env.Step(actions[i]);
    if (env.done()) {
      out.final[i] = env.Observe();
      out.final_results[i] = env.result();
      const int n = static_cast<int>(envs_.size());
      ResetToRunning(env, (env.trial().index + n) % static_cast<int>(env.eval_set().size()), n);
    }
  });
  return out;
}

std::vector<EnvObservation> VectorTrialEnv::Observe() {
  std::vector<EnvObservation> out(envs_.size());
  ForEach([&](size_t i) { out[i] = envs_[i]->Observe(); });
  return out;
}

}  // namespace rummage
