#include "planners/policies/builtin_policies.h"

namespace rummage {

void RegisterBuiltinPolicies(PolicyRegistry& registry) {
  for (PolicyInfo info : {SystematicPolicyInfo(), SimPolicyInfo(), SimGeomPolicyInfo(), ExpectedCostPolicyInfo(),
                          InformationGainPolicyInfo(), OraclePolicyInfo(), LookaheadPolicyInfo()}) {
    registry.Register(std::move(info));
  }
}

}  // namespace rummage
