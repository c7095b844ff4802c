#include "env/world.h"

namespace rummage {

bool IsArmFailure(Refusal refusal) {
  for (const Refusal arm : kArmFailures) {
    if (refusal == arm) return true;
  }
  return false;
}

const char* RefusalName(Refusal refusal) {
  switch (refusal) {
    case Refusal::kNone: return "none";
    case Refusal::kNoSuchContainer: return "no_such_container";
    case Refusal::kNoSuchObject: return "no_such_object";
    case Refusal::kAlreadyRemoved: return "already_removed";
    case Refusal::kNotSeen: return "not_seen";
    case Refusal::kBlocked: return "blocked";
    case Refusal::kNoIk: return "no_ik";
    case Refusal::kNoPath: return "no_path";
    case Refusal::kDropped: return "dropped";
    case Refusal::kArmCollision: return "arm_collision";
  }
  return "unknown";
}

}  // namespace rummage
