cmake_minimum_required(VERSION 3.22)
project(haptex VERSION 0.1.0 DESCRIPTION "Simulator for robotic haptic exploration" LANGUAGES C CXX)

# Options (project-prefixed). No global compile flags: everything goes through targets.
option(HAPTEX_BUILD_TESTS "Build the test suite" ON)
option(HAPTEX_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(HAPTEX_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
set(HAPTEX_SANITIZE "" CACHE STRING "Sanitizers to enable, e.g. address;undefined")

if(NOT DEFINED CMAKE_CXX_STANDARD)
  set(CMAKE_CXX_STANDARD 20)
endif()
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(HAPTEX_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/lib/haptex/plugins)
set(HAPTEX_TEST_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/lib/haptex/test_plugins)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(HaptexOptions)
include(HaptexDependencies)
include(HaptexPlugin)

add_subdirectory(engine)
add_subdirectory(plugins)

if(HAPTEX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
