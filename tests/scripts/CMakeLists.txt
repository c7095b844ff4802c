# scripts/: no #include goes up a layer (scripts/check_layers.py, docs/architecture.md), and the check itself
# catches one.
add_test(NAME LayeringCheck COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check_layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME LayeringCheckRefusesUpwardIncludes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering_check_test.sh ${PROJECT_SOURCE_DIR})
