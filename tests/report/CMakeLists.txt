# Reports (engine/src/report): unit tests of the HTML writer, and browser tests that run the real
# haptex binary and open the pages in headless Chromium (they fail when Chromium is missing).
add_executable(test_report report_test.cc)
target_link_libraries(test_report PRIVATE haptex::report haptex::sweep nlohmann_json::nlohmann_json
                      GTest::gtest GTest::gtest_main GTest::gmock)
haptex_target_defaults(test_report)
gtest_discover_tests(test_report WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                     PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(test_report_browser browser_test.cc)
target_include_directories(test_report_browser PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(test_report_browser PRIVATE nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_definitions(test_report_browser PRIVATE
  HAPTEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HAPTEX_BINARY_DIR="${PROJECT_BINARY_DIR}")
haptex_target_defaults(test_report_browser)
get_property(_report_plugins GLOBAL PROPERTY HAPTEX_PLUGIN_TARGETS)
add_dependencies(test_report_browser haptex ${_report_plugins})
gtest_discover_tests(test_report_browser WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                     PROPERTIES LABELS integration TIMEOUT 300 DISCOVERY_TIMEOUT 60)
