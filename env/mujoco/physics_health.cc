#include "env/mujoco/physics_health.h"

#include <mutex>

namespace rummage {
namespace {

thread_local long t_warning_messages = 0;

extern "C" void CountWarning(const char* /*message*/) { ++t_warning_messages; }

// MuJoCo expects its error handler not to return; an exception unwinds out of the engine call instead.
extern "C" void ThrowError(const char* message) { throw PhysicsError(std::string("MuJoCo error: ") + message); }

}  // namespace

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_warning = CountWarning;
    mju_user_error = ThrowError;
  });
}

const char* MujocoWarningName(int kind) {
  static const char* const kNames[mjNWARNING] = {"inertia",  "contact_full", "constraint_full", "visual_geom_full",
                                                 "bad_qpos", "bad_qvel",     "bad_qacc",        "bad_ctrl"};
  return kind >= 0 && kind < mjNWARNING ? kNames[kind] : "other";
}

WarningCounter::WarningCounter(const mjData* data) : data_(data) {
  InstallMujocoHandlers();
  for (int k = 0; k < mjNWARNING; ++k) before_[static_cast<size_t>(k)] = data_->warning[k].number;
  time_before_ = data_->time;
  messages_before_ = t_warning_messages;
}

std::map<std::string, int> WarningCounter::Take() {
  std::map<std::string, int> counts;
  long with_kind = 0;
  for (int k = 0; k < mjNWARNING; ++k) {
    // After MuJoCo's own reset the statistics start again from 0 (1 for the kind that caused it).
    const int now = data_->warning[k].number, was = before_[static_cast<size_t>(k)];
    const int n = WasReset() || now < was ? now : now - was;
    if (n > 0) counts[MujocoWarningName(k)] += n;
    with_kind += n;
    before_[static_cast<size_t>(k)] = now;
  }
  // MuJoCo calls the handler only for a kind's first occurrence since the data was last reset; messages beyond the
  // counted kinds have no kind.
  const long messages = t_warning_messages - messages_before_;
  if (messages > with_kind) counts["other"] += static_cast<int>(messages - with_kind);
  messages_before_ = t_warning_messages;
  time_before_ = data_->time;
  return counts;
}

bool WarningCounter::Unstable() const {
  for (int k : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC}) {
    if (data_->warning[k].number != before_[static_cast<size_t>(k)] || (WasReset() && data_->warning[k].number > 0)) {
      return true;
    }
  }
  return false;
}

}  // namespace rummage
