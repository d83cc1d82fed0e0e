# haptex_add_plugin(<target> SOURCES ... [TEST])
# A plugin is a MODULE library that links only haptex::plugin_api, exports only the entry
# symbol (hidden visibility) and refuses undefined symbols at link time, so a plugin can never
# bind by accident to a library of the wrong precision. TEST plugins go to a separate folder
# that the host only searches when told to (tests use HAPTEX_PLUGIN_PATH).
function(haptex_add_plugin target)
  cmake_parse_arguments(ARG "TEST" "" "SOURCES" ${ARGN})
  add_library(${target} MODULE ${ARG_SOURCES})
  if(ARG_TEST)
    set_property(GLOBAL APPEND PROPERTY HAPTEX_TEST_PLUGIN_TARGETS ${target})
  else()
    set_property(GLOBAL APPEND PROPERTY HAPTEX_PLUGIN_TARGETS ${target})
  endif()
  target_link_libraries(${target} PRIVATE haptex::plugin_api)
  haptex_target_defaults(${target})
  if(ARG_TEST)
    set(_dir ${HAPTEX_TEST_PLUGIN_OUTPUT_DIR})
  else()
    set(_dir ${HAPTEX_PLUGIN_OUTPUT_DIR})
  endif()
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    LIBRARY_OUTPUT_DIRECTORY ${_dir}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(NOT HAPTEX_SANITIZE)
    target_link_options(${target} PRIVATE -Wl,--no-undefined)
  endif()
endfunction()
