// What Python holds of the search's state: references into a running episode (its context, belief, per-container
// beliefs, generator), each with a token that says whether the episode it points into is still there. An
// environment's reset or close and the end of a policy's call make the token stale, and every use of a stale
// reference raises RuntimeError instead of reading freed memory. And the guard that keeps two Python threads from
// using one environment at once while the GIL is released.
#pragma once

#include <memory>
#include <stdexcept>

#include "planners/policy.h"

namespace rummage::python {

class Token {
 public:
  Token() : alive_(std::make_shared<bool>(true)) {}
  void Check() const {
    if (!*alive_) {
      throw std::logic_error("this search context (or what was read from it) belongs to an episode that is over or "
                             "was reset, or to a policy call that returned; use the current one");
    }
  }
  void Expire() const { *alive_ = false; }

 private:
  std::shared_ptr<bool> alive_;
};

template <typename T>
struct Handle {
  T* target = nullptr;
  Token token;
  T& get() const {
    token.Check();
    return *target;
  }
};

using ContextHandle = Handle<SearchContext>;
using BeliefHandle = Handle<SearchBelief>;
using ContainerBeliefHandle = Handle<ContainerBelief>;

// A generator Python made (Rng(seed)), or the trial's, reached through a context.
struct RngHandle {
  std::shared_ptr<Rng> owned;
  Handle<Rng> borrowed;
  Rng& get() const { return owned ? *owned : borrowed.get(); }
};

// Expires its token when the call it guards returns, however it returns.
class CallToken {
 public:
  CallToken() = default;
  ~CallToken() { token_.Expire(); }
  CallToken(const CallToken&) = delete;
  CallToken& operator=(const CallToken&) = delete;
  const Token& token() const { return token_; }

 private:
  Token token_;
};

// Marks an environment in use while a call of it runs with the GIL released: another Python thread's call of the
// same environment (a close during a step) raises instead of racing it. Set and cleared with the GIL held.
class InUse {
 public:
  explicit InUse(bool& busy) : busy_(busy) {
    if (busy_) throw std::logic_error("the environment is in use by another thread's call");
    busy_ = true;
  }
  ~InUse() { busy_ = false; }
  InUse(const InUse&) = delete;
  InUse& operator=(const InUse&) = delete;

 private:
  bool& busy_;
};

}  // namespace rummage::python
