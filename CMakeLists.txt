cmake_minimum_required(VERSION 3.25)
project(rummage VERSION 0.2.0 DESCRIPTION "Manipulation-based search for occluded objects" LANGUAGES CXX)

# C++20 reaches every target through its libraries' target_compile_features (cmake/library.cmake), and so reaches
# whoever links the installed package.
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Shared libraries by default: a policy plugin and the rummage program must share one copy of the registry, the
# policy base class and the belief code. Installed binaries find them through a relative RPATH. The choice is the
# user's (-DBUILD_SHARED_LIBS=OFF), but only the shared build is built and tested here, and plugins need it.
option(BUILD_SHARED_LIBS "Build shared libraries (plugins need them)" ON)
include(GNUInstallDirs)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
# The build tree has the install tree's layout (programs in bin/, libraries in lib/), so build-tree and installed
# binaries share that one relative RUNPATH. CMake's build-tree RUNPATH would otherwise be padded with ":" (empty
# entries, which make the loader search the current folder) to leave room for rewriting it at install.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(CMAKE_BUILD_WITH_INSTALL_RPATH ON)

option(RUMMAGE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(RUMMAGE_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
option(RUMMAGE_BUILD_PYTHON "Build the Python module rummage (pybind11) and Python policies in the CLI" ON)
option(RUMMAGE_BUILD_FUZZERS "Build the libFuzzer harnesses (clang with -fsanitize=fuzzer-no-link; the asan preset)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

include(cmake/dependencies.cmake)
include(cmake/warnings.cmake)
include(cmake/library.cmake)

add_subdirectory(core)
add_subdirectory(inference)
add_subdirectory(env)
add_subdirectory(planners)
add_subdirectory(benchmark)
if(RUMMAGE_BUILD_TESTS)
  enable_testing()  # here already: the Python module's pytest suites are ctest tests too
endif()
# The Python module, and the Python policies the rummage program can load (--python-policy).
if(RUMMAGE_BUILD_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(cli)

include(cmake/install.cmake)

if(RUMMAGE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
