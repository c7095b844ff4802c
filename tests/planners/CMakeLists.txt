# planners/: the policies, the episode loop, the plugin ABI; plugins/ holds plugins that misbehave in one way each,
# for the plugin loader's tests (tests/cli/hardening_test.cc loads them through the program).
rummage_test_program(rummage_planners_tests
  policies_test.cc
  one_target_test.cc
  lookahead_test.cc
  episode_test.cc
  plugin_abi_test.cc)
target_link_libraries(rummage_planners_tests PRIVATE rummage::planners rummage::bench_runner fmt::fmt)
target_compile_definitions(rummage_planners_tests PRIVATE
  RUMMAGE_PLUGIN_API_HEADERS="${RUMMAGE_PLUGIN_API_HEADERS}")

set(misbehaviours throw_int null_factory data_symbol choose_throws shared_name)
set(misbehaviour_code 1)
set(rummage_test_plugin_definitions "")
foreach(kind ${misbehaviours})
  add_library(rummage_test_plugin_${kind} MODULE plugins/misbehaving_plugin.cc)
  target_link_libraries(rummage_test_plugin_${kind} PRIVATE rummage::planners)
  target_compile_definitions(rummage_test_plugin_${kind} PRIVATE MISBEHAVIOUR=${misbehaviour_code})
  list(APPEND rummage_test_plugin_definitions
       RUMMAGE_TEST_PLUGIN_${misbehaviour_code}="$<TARGET_FILE:rummage_test_plugin_${kind}>")
  math(EXPR misbehaviour_code "${misbehaviour_code} + 1")
endforeach()
set(rummage_test_plugins ${misbehaviours})
list(TRANSFORM rummage_test_plugins PREPEND rummage_test_plugin_)
set(rummage_test_plugins ${rummage_test_plugins} PARENT_SCOPE)
set(rummage_test_plugin_definitions ${rummage_test_plugin_definitions} PARENT_SCOPE)

# The example plugin, built against the installed package, loaded and run by the installed rummage.
add_test(NAME PluginBuiltAgainstInstalledPackage
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plugin_install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(PluginBuiltAgainstInstalledPackage PROPERTIES TIMEOUT 600 FIXTURES_REQUIRED no_mujoco_log)
