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
