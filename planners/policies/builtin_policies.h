// Descriptions (name, parameters, factory) of the built-in policies, one per file.
#pragma once

#include "planners/policy_registry.h"

namespace rummage {

PolicyInfo SystematicPolicyInfo();
PolicyInfo SimPolicyInfo();
PolicyInfo SimGeomPolicyInfo();
PolicyInfo ExpectedCostPolicyInfo();
PolicyInfo InformationGainPolicyInfo();
PolicyInfo OraclePolicyInfo();
PolicyInfo LookaheadPolicyInfo();

}  // namespace rummage
