include(GoogleTest)

# The tests mirror the source: tests/<layer>/ holds the tests of <layer>/ (its subfolders those of its
# subfolders), and each layer's folder builds one test program. What they all share: the helpers (source paths,
# temporary files, running the rummage program, the kitchen fixtures).
add_library(rummage_test_support STATIC test_helpers.cc)
target_link_libraries(rummage_test_support PUBLIC rummage::inference rummage::mujoco rummage::shelf_sim
  GTest::gtest GTest::gmock)
target_compile_definitions(rummage_test_support PUBLIC
  RUMMAGE_CLI_PATH="$<TARGET_FILE:rummage>"
  RUMMAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(rummage_test_support rummage)
rummage_set_warnings(rummage_test_support)

# rummage_test_program(NAME source...): a GoogleTest program whose every test ctest runs on its own.
function(rummage_test_program name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE rummage_test_support GTest::gtest_main)
  rummage_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 FIXTURES_REQUIRED no_mujoco_log)
endfunction()

add_subdirectory(core)
add_subdirectory(inference)
add_subdirectory(env)
add_subdirectory(planners)
add_subdirectory(benchmark)
add_subdirectory(cli)
add_subdirectory(scripts)

# MuJoCo's default warning handler appends to a MUJOCO_LOG.TXT in the working folder; Rummage installs its own.
# After every test has run, no such file may exist anywhere in the source or build tree (stale ones are removed
# before the tests start, so only this run's can fail it).
set(find_logs "find '${PROJECT_SOURCE_DIR}' '${PROJECT_BINARY_DIR}' -name MUJOCO_LOG.TXT")
add_test(NAME RemoveStaleMujocoLogs COMMAND bash -c "${find_logs} -delete")
set_tests_properties(RemoveStaleMujocoLogs PROPERTIES FIXTURES_SETUP no_mujoco_log)
add_test(NAME NoMujocoLogLeftBehind COMMAND bash -c "logs=$(${find_logs}); [ -z \"$logs\" ] || { echo \"MuJoCo wrote: $logs\"; exit 1; }")
set_tests_properties(NoMujocoLogLeftBehind PROPERTIES FIXTURES_CLEANUP no_mujoco_log)

if(RUMMAGE_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
