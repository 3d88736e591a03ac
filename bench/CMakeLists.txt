# Google Benchmark targets; bench/run.sh runs them and keeps the JSON.
find_package(benchmark REQUIRED)
add_executable(regolith_bench bench_engine.cpp beds.cpp)
target_link_libraries(regolith_bench PRIVATE regolith_engine benchmark::benchmark regolith_warnings)
