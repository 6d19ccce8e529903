# Google Benchmark programs (JSON with --benchmark_format=json) and the
# scaling harness; bench/run.sh runs them all and rewrites bench/RESULTS.md.
find_package(benchmark REQUIRED)

function(rbfnav_add_benchmark name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE rbfnav::engine benchmark::benchmark rbfnav_warnings ${ARGN})
  target_compile_definitions(${name} PRIVATE RBFNAV_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
endfunction()

rbfnav_add_benchmark(kernel_benchmark)
rbfnav_add_benchmark(network_benchmark TBB::tbb)
rbfnav_add_benchmark(replay_benchmark)
add_executable(scaling_benchmark scaling_benchmark.cpp)
target_link_libraries(scaling_benchmark PRIVATE rbfnav::experiments nlohmann_json::nlohmann_json rbfnav_warnings)
add_executable(preset_cost_benchmark preset_cost_benchmark.cpp)
target_link_libraries(preset_cost_benchmark PRIVATE rbfnav::engine nlohmann_json::nlohmann_json rbfnav_warnings)
target_compile_definitions(preset_cost_benchmark PRIVATE RBFNAV_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
