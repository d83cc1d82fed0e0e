# One test executable per folder under tests/engine/ (and tests/integration/), built from every
# *_test.cc in it. Labels let CI pick suites: ctest -L unit | integration | golden.

# haptex_test_folder(<folder> LABEL <label> LIBS ...)
function(haptex_test_folder folder)
  cmake_parse_arguments(ARG "" "LABEL" "LIBS" ${ARGN})
  file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cc)
  if(NOT _sources)
    return()
  endif()
  string(REPLACE "/" "_" _name "test_${folder}")
  add_executable(${_name} ${_sources})
  target_link_libraries(${_name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_include_directories(${_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${_name} PRIVATE
    HAPTEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HAPTEX_BINARY_DIR="${PROJECT_BINARY_DIR}"
    HAPTEX_TEST_PLUGIN_DIR="${HAPTEX_TEST_PLUGIN_OUTPUT_DIR}"
    HAPTEX_PLUGIN_DIR="${HAPTEX_PLUGIN_OUTPUT_DIR}")
  haptex_target_defaults(${_name})
  gtest_discover_tests(${_name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       PROPERTIES LABELS ${ARG_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(plugins)
if(HAPTEX_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/CMakeLists.txt)
  add_subdirectory(benchmarks)
endif()

haptex_test_folder(engine/core LABEL unit LIBS haptex::core)
haptex_test_folder(engine/objects LABEL unit LIBS haptex::objects)
haptex_test_folder(engine/geometry LABEL unit LIBS haptex::geometry haptex::objects haptex::world)
haptex_test_folder(engine/world LABEL unit LIBS haptex::world)
haptex_test_folder(engine/experiment LABEL unit LIBS haptex::experiment)
haptex_test_folder(engine/plugin_host LABEL unit LIBS haptex::plugin_host)
add_dependencies(test_engine_plugin_host haptex_test_plugins)
haptex_test_folder(engine/kinematics LABEL unit LIBS haptex::kinematics)
haptex_test_folder(engine/grasp LABEL unit LIBS haptex::grasp)
haptex_test_folder(engine/phase LABEL unit LIBS haptex::phase)
haptex_test_folder(engine/estimation LABEL unit LIBS haptex::estimation)
haptex_test_folder(engine/sensors LABEL unit LIBS haptex::plugin_api ${CMAKE_DL_LIBS})
if(TARGET test_engine_sensors)
  add_dependencies(test_engine_sensors tactile_array fingertip_force dynamic_sensors)
endif()
haptex_test_folder(engine/runner LABEL unit LIBS haptex::runner)
haptex_test_folder(engine/object_model LABEL unit LIBS haptex::runner haptex::estimation nlohmann_json::nlohmann_json)
haptex_test_folder(integration LABEL integration LIBS haptex::runner)
haptex_test_folder(golden LABEL golden LIBS haptex::runner)
haptex_test_folder(sweep LABEL sweep LIBS haptex::sweep)
if(TARGET haptex_report AND TARGET haptex AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/report/CMakeLists.txt)
  add_subdirectory(report)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/perf/CMakeLists.txt)
  add_subdirectory(perf)
endif()

# End-to-end suites run the real executable with the real plugins.
get_property(_plugins GLOBAL PROPERTY HAPTEX_PLUGIN_TARGETS)
get_property(_test_plugins GLOBAL PROPERTY HAPTEX_TEST_PLUGIN_TARGETS)
foreach(_t test_integration test_golden test_sweep)
  if(TARGET ${_t})
    target_link_libraries(${_t} PRIVATE nlohmann_json::nlohmann_json)
    add_dependencies(${_t} haptex ${_plugins} ${_test_plugins})
  endif()
endforeach()

# Dependency walls: Bullet, Ceres, assimp and YAML each behind one module; std-only public headers.
add_test(NAME dependency_walls COMMAND ${PROJECT_SOURCE_DIR}/tools/check_includes)
set_tests_properties(dependency_walls PROPERTIES LABELS "unit")

# Header hygiene: each public header compiles alone with only the standard library (C++17), and
# the C ABI header is valid C.
add_test(NAME header_hygiene COMMAND ${PROJECT_SOURCE_DIR}/tools/check_headers)
set_tests_properties(header_hygiene PROPERTIES LABELS "unit"
  ENVIRONMENT "CXX=${CMAKE_CXX_COMPILER};CC=${CMAKE_C_COMPILER}")
# the object-model test loads the estimator plugins (and a controller, to check the wrong-kind refusal)
if(TARGET test_engine_object_model AND TARGET curvature_estimators AND TARGET hold_impedance)
  add_dependencies(test_engine_object_model curvature_estimators hold_impedance)
endif()
