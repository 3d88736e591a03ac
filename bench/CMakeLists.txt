# Google Benchmark targets; bench/run.sh runs them and keeps the JSON.
find_package(benchmark REQUIRED)
add_executable(regolith_bench bench_engine.cpp beds.cpp)
target_link_libraries(regolith_bench PRIVATE regolith_engine benchmark::benchmark regolith_warnings)

# Segmentation against synthetic phantoms: `ctest -L validation` (results in docs/segmentation.md).
add_executable(regolith_segmentation_validation segmentation_validation.cpp)
target_link_libraries(regolith_segmentation_validation PRIVATE regolith_preprocessing regolith_warnings)
add_test(NAME segmentation_validation COMMAND regolith_segmentation_validation)
set_tests_properties(segmentation_validation PROPERTIES LABELS validation TIMEOUT 1200)

# regolith's side of bench/compare-peers.sh (issue 7's cases B1/B2 against LIGGGHTS).
add_executable(regolith_peers peers_main.cpp columns.cpp beds.cpp)
target_link_libraries(regolith_peers PRIVATE regolith_engine regolith_warnings)
