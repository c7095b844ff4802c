#include "env/world.h"

namespace rummage {

bool IsArmFailure(Refusal refusal) {
  for (const Refusal arm : kArmFailures) {
    if (refusal == arm) return true;
  }
  return false;
}

const char* RefusalName(Refusal refusal) { return NameIn(kRefusalNames, refusal); }

}  // namespace rummage
