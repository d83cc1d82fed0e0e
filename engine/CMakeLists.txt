# Engine modules. Each heavy dependency is linked PRIVATE by exactly one module:
#   Bullet -> world, YAML -> experiment (and sweep-file parsing in sweep, to fold into experiment),
#   Ceres -> estimation, assimp -> geometry, Clipper -> objects (polygon_union.cc).
# Modules list their sources by folder (CONFIGURE_DEPENDS re-globs when files are added).

add_library(haptex_plugin_api INTERFACE)
add_library(haptex::plugin_api ALIAS haptex_plugin_api)
target_include_directories(haptex_plugin_api INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(haptex_plugin_api INTERFACE cxx_std_17)

# haptex_module(<name> [DEPS ...] [PRIVATE_DEPS ...])
function(haptex_module name)
  cmake_parse_arguments(ARG "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/*.cc)
  if(NOT _sources)  # a module still being written: keep the build configurable
    set(_sources ${CMAKE_CURRENT_BINARY_DIR}/empty_${name}.cc)
    file(WRITE ${_sources} "// no sources yet\n")
  endif()
  add_library(haptex_${name} STATIC ${_sources})
  add_library(haptex::${name} ALIAS haptex_${name})
  target_include_directories(haptex_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(haptex_${name} PUBLIC haptex::plugin_api ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  haptex_target_defaults(haptex_${name})
endfunction()

haptex_module(core)
target_compile_definitions(haptex_core PRIVATE
  HAPTEX_VERSION="${PROJECT_VERSION}"
  HAPTEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HAPTEX_BUILD_PLUGIN_DIR="${HAPTEX_PLUGIN_OUTPUT_DIR}")
haptex_module(geometry DEPS haptex::core PRIVATE_DEPS assimp::assimp Eigen3::Eigen)
haptex_module(objects DEPS haptex::core haptex::geometry PRIVATE_DEPS PkgConfig::POLYCLIPPING)
haptex_module(world DEPS haptex::core haptex::objects PRIVATE_DEPS Bullet::Bullet64)
haptex_module(plugin_host DEPS haptex::core haptex::experiment PRIVATE_DEPS ${CMAKE_DL_LIBS})
haptex_module(experiment DEPS haptex::core PRIVATE_DEPS ${HAPTEX_YAML_TARGET})
haptex_module(kinematics DEPS haptex::core Eigen3::Eigen)
haptex_module(grasp DEPS haptex::core Eigen3::Eigen)
haptex_module(phase DEPS haptex::core haptex::grasp)
haptex_module(estimation DEPS haptex::core Eigen3::Eigen PRIVATE_DEPS Ceres::ceres)
haptex_module(runner DEPS haptex::core haptex::objects haptex::world haptex::plugin_host
              haptex::experiment haptex::kinematics haptex::phase haptex::grasp PRIVATE_DEPS nlohmann_json::nlohmann_json)
haptex_module(sweep DEPS haptex::core haptex::experiment haptex::plugin_host PRIVATE_DEPS nlohmann_json::nlohmann_json ${HAPTEX_YAML_TARGET})
haptex_module(report DEPS haptex::core haptex::experiment haptex::objects haptex::sweep PRIVATE_DEPS nlohmann_json::nlohmann_json)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/apps/haptex_main.cc)
  add_executable(haptex apps/haptex_main.cc apps/sweep_commands.cc)
  target_link_libraries(haptex PRIVATE haptex::runner haptex::sweep haptex::report CLI11::CLI11 nlohmann_json::nlohmann_json)
  haptex_target_defaults(haptex)
endif()
