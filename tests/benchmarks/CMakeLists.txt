# Google Benchmark executables (HAPTEX_BUILD_BENCHMARKS). Run from build/bin, e.g.
#   ./bench_estimation --benchmark_repetitions=9 --benchmark_report_aggregates_only=true
# and read the median row. Timings on the 2-core VMs vary by about ±25 % between processes.

add_executable(bench_estimation estimation_bench.cc)
target_link_libraries(bench_estimation PRIVATE haptex::estimation benchmark::benchmark)
haptex_target_defaults(bench_estimation)

# Tactile array and fingertip force sensors: one 8×8 image from a sphere contact (model and the
# built plugins through dlopen, as the host calls them).
add_executable(bench_sensors sensors_bench.cc)
target_link_libraries(bench_sensors PRIVATE haptex::plugin_api haptex::objects benchmark::benchmark ${CMAKE_DL_LIBS})
target_compile_definitions(bench_sensors PRIVATE HAPTEX_PLUGIN_DIR="${HAPTEX_PLUGIN_OUTPUT_DIR}")
add_dependencies(bench_sensors tactile_array fingertip_force)
haptex_target_defaults(bench_sensors)

# The paper's scenes against the raw physics limit, with the ratios printed at the end (issue 7;
# run it through tools/bench). Needs the haptex executable (peak memory of a child run) and the
# plugins the experiments name.
add_executable(bench_trial trial_bench.cc)
target_link_libraries(bench_trial PRIVATE haptex::runner haptex::estimation benchmark::benchmark)
target_compile_definitions(bench_trial PRIVATE HAPTEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               HAPTEX_BINARY_DIR="${PROJECT_BINARY_DIR}")
get_property(_bench_plugins GLOBAL PROPERTY HAPTEX_PLUGIN_TARGETS)
add_dependencies(bench_trial haptex ${_bench_plugins})
haptex_target_defaults(bench_trial)
