# The Python module `rummage` (python/rummage: pure Python; _rummage: the pybind11 binding of the C++ interfaces).
# The build tree holds it where an install puts it, below the libraries' folder, so one relative RUNPATH serves
# both: import it from the build tree with PYTHONPATH=<build>/${RUMMAGE_PYTHON_DIR}.
#
# Python and pybind11 are found in cmake/dependencies.cmake (the rummage program links pybind11::embed too).

# Where Debian's python3 finds packages under the prefix: /usr/lib/python3/dist-packages for /usr, else
# <prefix>/lib/python3.X/dist-packages (e.g. /usr/local/lib/python3.11/dist-packages).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(rummage_default_python_dir lib/python3/dist-packages)
else()
  set(rummage_default_python_dir lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
endif()
set(RUMMAGE_PYTHON_DIR ${rummage_default_python_dir} CACHE STRING "Python package folder, relative to the prefix")
set(rummage_python_build_dir ${PROJECT_BINARY_DIR}/${RUMMAGE_PYTHON_DIR}/rummage)

# A Python class as a registered policy: in the extension and in the rummage program (cli/python_policies.cc).
add_library(rummage_python_policy OBJECT bindings/python_policy.cc)
target_link_libraries(rummage_python_policy PUBLIC rummage::planners pybind11::headers Python::Module)
target_compile_features(rummage_python_policy PUBLIC cxx_std_20)
set_target_properties(rummage_python_policy PROPERTIES POSITION_INDEPENDENT_CODE ON)
rummage_set_warnings(rummage_python_policy)

pybind11_add_module(_rummage MODULE
  bindings/module.cc
  bindings/registry_bindings.cc
  bindings/context_bindings.cc
  bindings/env_bindings.cc
  bindings/vector_env_bindings.cc
  bindings/policy_bindings.cc
  bindings/bench_bindings.cc)
target_link_libraries(_rummage PRIVATE rummage_python_policy rummage::bench_runner rummage::video rummage::shelf_sim rummage::mujoco rummage::planners
                                       rummage::env rummage::inference fmt::fmt)
rummage_set_warnings(_rummage)
target_compile_features(_rummage PRIVATE cxx_std_20)
file(RELATIVE_PATH rummage_python_to_lib ${CMAKE_INSTALL_PREFIX}/${RUMMAGE_PYTHON_DIR}/rummage
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
set_target_properties(_rummage PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${rummage_python_build_dir}
  INSTALL_RPATH "$ORIGIN/${rummage_python_to_lib}")

# The pure Python files, copied beside the extension at every build.
file(GLOB rummage_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rummage/*.py)
foreach(source ${rummage_python_sources})
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${rummage_python_build_dir}/${name} COPYONLY)
endforeach()

install(TARGETS _rummage LIBRARY DESTINATION ${RUMMAGE_PYTHON_DIR}/rummage)
install(FILES ${rummage_python_sources} DESTINATION ${RUMMAGE_PYTHON_DIR}/rummage)

# Under AddressSanitizer (the asan preset) the module needs the sanitizer runtime loaded before anything else, and
# Debian's python3 is not instrumented: the tests preload clang's shared runtime, which has the UBSan handlers and
# the coverage hooks of -fsanitize=fuzzer-no-link too. (The preset's programs link the runtime statically.)
set(rummage_python_test_env
    "PYTHONPATH=${PROJECT_BINARY_DIR}/${RUMMAGE_PYTHON_DIR}:${CMAKE_CURRENT_SOURCE_DIR}/examples:${PROJECT_SOURCE_DIR}/tests/python"
    "RUMMAGE_BIN=$<TARGET_FILE:rummage>" PYTHONDONTWRITEBYTECODE=1)
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libclang_rt.asan-${CMAKE_SYSTEM_PROCESSOR}.so
                  OUTPUT_VARIABLE rummage_asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT EXISTS "${rummage_asan_runtime}")
    message(FATAL_ERROR "The Python tests under AddressSanitizer need ${CMAKE_CXX_COMPILER}'s shared runtime "
                        "(libclang_rt.asan-${CMAKE_SYSTEM_PROCESSOR}.so); it printed '${rummage_asan_runtime}'")
  endif()
  list(APPEND rummage_python_test_env "LD_PRELOAD=${rummage_asan_runtime}")
endif()

# The pytest suites (tests/python, Debian's python3-pytest), one ctest per file so ctest -j runs them side by side.
if(RUMMAGE_BUILD_TESTS)
  set(rummage_python_test_dir ${PROJECT_SOURCE_DIR}/tests/python)
  file(GLOB rummage_python_tests CONFIGURE_DEPENDS ${rummage_python_test_dir}/test_*.py)
  foreach(test_file ${rummage_python_tests})
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME python.${test_name}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
             WORKING_DIRECTORY ${rummage_python_test_dir})
    set_tests_properties(python.${test_name} PROPERTIES
      ENVIRONMENT "${rummage_python_test_env}"
      FIXTURES_REQUIRED no_mujoco_log TIMEOUT 600
      # pytest's "no tests ran" (a file skipped whole, e.g. Gymnasium's where it is not installed): ctest says skipped.
      SKIP_RETURN_CODE 5)
  endforeach()
endif()

# The module from an installed tree (cmake --install into a scratch prefix), as the installed-plugin test does.
if(RUMMAGE_BUILD_TESTS)
  add_test(NAME python.installed_module
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/python/installed_module_test.sh ${PROJECT_BINARY_DIR}
                   ${Python_EXECUTABLE} ${RUMMAGE_PYTHON_DIR})
  set_tests_properties(python.installed_module PROPERTIES TIMEOUT 600 FIXTURES_REQUIRED no_mujoco_log)
endif()
