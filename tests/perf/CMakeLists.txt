# Performance properties that are tests, not timings (issue 7). The allocation test replaces the
# C allocator, which the sanitizers replace too: not built under HAPTEX_SANITIZE.
if(NOT HAPTEX_SANITIZE)
  add_executable(test_perf_allocations allocation_test.cc)
  target_link_libraries(test_perf_allocations PRIVATE haptex::runner GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_perf_allocations PRIVATE HAPTEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Exported, so the shared libraries and plugins bind to the counting malloc; names in backtraces.
  set_target_properties(test_perf_allocations PROPERTIES ENABLE_EXPORTS ON)
  haptex_target_defaults(test_perf_allocations)
  get_property(_perf_plugins GLOBAL PROPERTY HAPTEX_PLUGIN_TARGETS)
  add_dependencies(test_perf_allocations ${_perf_plugins})
  gtest_discover_tests(test_perf_allocations WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       PROPERTIES LABELS perf DISCOVERY_TIMEOUT 60)
endif()
