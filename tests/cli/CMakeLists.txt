# cli/: the rummage program end to end, its errors, and the misbehaving plugins (tests/planners/plugins/).
rummage_test_program(rummage_cli_tests
  cli_test.cc
  hardening_test.cc)
target_compile_definitions(rummage_cli_tests PRIVATE ${rummage_test_plugin_definitions})
add_dependencies(rummage_cli_tests ${rummage_test_plugins})
