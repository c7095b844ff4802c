rummage_library(planners
  policy.cc
  episode.cc
  search_belief.cc
  policy_registry.cc
  plugin_loader.cc
  policies/policy_helpers.cc
  policies/systematic_policy.cc
  policies/greedy_container_policy.cc
  policies/removal_scoring_policy.cc
  policies/oracle_policy.cc
  policies/particle_world.cc
  policies/lookahead_policy.cc
  policies/builtin_policies.cc)
# The World interface and domain vocabulary come from env's headers; a policy never includes a backend.
target_link_libraries(rummage_planners PUBLIC rummage::inference rummage::env PRIVATE ${CMAKE_DL_LIBS} fmt::fmt)
