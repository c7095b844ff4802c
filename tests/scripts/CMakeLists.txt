# scripts/: no #include goes up a layer (scripts/check_layers.py, docs/architecture.md), and the check itself
# catches one.
add_test(NAME LayeringCheck COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check_layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME LayeringCheckRefusesUpwardIncludes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering_check_test.sh ${PROJECT_SOURCE_DIR})

# scripts/profile_trials.py: how perf samples are sorted into stages and turned into seconds (perf itself is not
# needed for this). pytest is Debian's, found with the Python module's interpreter.
if(Python_EXECUTABLE)
  add_test(NAME ProfileTrialsSortsSamplesByStage
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_profile_trials.py)
endif()
