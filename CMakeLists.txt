cmake_minimum_required(VERSION 3.25)
project(rummage VERSION 0.1.0 DESCRIPTION "Manipulation-based search for occluded objects" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RUMMAGE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(RUMMAGE_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

include(cmake/dependencies.cmake)
include(cmake/warnings.cmake)

add_subdirectory(core)
add_subdirectory(inference)
add_subdirectory(env)
add_subdirectory(planners)
add_subdirectory(benchmark)
add_subdirectory(cli)

if(RUMMAGE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
