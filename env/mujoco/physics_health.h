// MuJoCo's warnings and errors, kept out of the working folder and counted per step. MuJoCo's default handlers
// print to stdout and append to a MUJOCO_LOG.TXT in whatever folder the program runs in; these hooks, installed once
// per process, count warnings instead (per thread: trials run on several threads) and turn a MuJoCo error, which
// would otherwise exit the process, into an exception.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <map>
#include <stdexcept>
#include <string>

namespace rummage {

class PhysicsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Idempotent and thread-safe.
void InstallMujocoHandlers();

// The record's name of MuJoCo's warning kind (mjWARN_*): "inertia", "contact_full", "constraint_full",
// "visual_geom_full", "bad_qpos", "bad_qvel", "bad_qacc", "bad_ctrl".
const char* MujocoWarningName(int kind);

// Counts warnings raised on this thread between its construction and Take(): per kind from mjData's warning
// statistics, and as "other" for warnings MuJoCo raises without a kind.
class WarningCounter {
 public:
  explicit WarningCounter(const mjData* data);
  // Warnings since construction (or the last Take) by kind name; only kinds that occurred.
  std::map<std::string, int> Take();
  // Whether a bad qpos/qvel/qacc occurred since construction: MuJoCo then resets the simulation.
  bool Unstable() const;

 private:
  // MuJoCo resets a diverged simulation itself (mj_resetData, time back to 0) and then sets that warning's count to
  // 1, so a divergence shows as a count that changed or as time that went back.
  bool WasReset() const { return data_->time < time_before_; }

  const mjData* data_;
  std::array<int, mjNWARNING> before_{};
  double time_before_ = 0.0;
  long messages_before_ = 0;
};

}  // namespace rummage
