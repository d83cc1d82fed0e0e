# Test plugins: real shared libraries, most of them broken on purpose, so that the plugin host's
# failure paths are exercised with what dlopen really does (STYLE.md habit 6). They are built as
# TEST plugins into ${HAPTEX_TEST_PLUGIN_OUTPUT_DIR}, never into the normal plugin folder, and each
# links only haptex::plugin_api. Tests depend on the umbrella target haptex_test_plugins.
#
#   haptex_test_good_controller  haptex.test.good_controller: every parameter type, known output
#   haptex_test_missing_entry    exports no haptex_plugin_entry
#   haptex_test_wrong_abi        library table with abi_version 999
#   haptex_test_wrong_scalar     library table with scalar_size 4
#   haptex_test_create_fails     haptex.test.create_fails: constructor throws
#   haptex_test_step_throws      haptex.test.step_throws: step throws
#   haptex_test_step_aborts      haptex.test.step_aborts: step calls abort() (the process dies);
#                                built into the subfolder crashing/ so that the plugin-host tests,
#                                which list the main folder, do not see it (the sweep tests add it)
#   haptex_test_duplicate_a/_b   two libraries, both named haptex.test.duplicate
#   haptex_test_planner          haptex.test.planner: planner kind (wrong-kind checks)
#   haptex_test_bad_param        haptex.test.bad_param: a default outside its range
#   haptex_test_repeated         haptex.test.repeated: same descriptor listed twice (harmless)

add_custom_target(haptex_test_plugins)

function(haptex_test_plugin target)
  haptex_add_plugin(${target} TEST SOURCES ${ARGN})
  add_dependencies(haptex_test_plugins ${target})
endfunction()

haptex_test_plugin(haptex_test_good_controller good_controller.cc)
haptex_test_plugin(haptex_test_missing_entry missing_entry.cc)
haptex_test_plugin(haptex_test_wrong_abi wrong_abi.cc)
haptex_test_plugin(haptex_test_wrong_scalar wrong_scalar.cc)
haptex_test_plugin(haptex_test_create_fails create_fails.cc)
haptex_test_plugin(haptex_test_step_throws step_throws.cc)
haptex_test_plugin(haptex_test_step_aborts step_aborts.cc)
set_target_properties(haptex_test_step_aborts PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${HAPTEX_TEST_PLUGIN_OUTPUT_DIR}/crashing)
haptex_test_plugin(haptex_test_duplicate_a duplicate.cc)
target_compile_definitions(haptex_test_duplicate_a PRIVATE HAPTEX_TEST_DUPLICATE_VARIANT="a")
haptex_test_plugin(haptex_test_duplicate_b duplicate.cc)
target_compile_definitions(haptex_test_duplicate_b PRIVATE HAPTEX_TEST_DUPLICATE_VARIANT="b")
haptex_test_plugin(haptex_test_planner planner.cc)
haptex_test_plugin(haptex_test_bad_param bad_param.cc)
haptex_test_plugin(haptex_test_repeated repeated.cc)
