# Google Benchmark targets; bench/run.sh runs them and keeps the JSON.
find_package(benchmark REQUIRED)
add_executable(regolith_bench bench_engine.cpp beds.cpp columns.cpp)
target_link_libraries(regolith_bench PRIVATE regolith_engine benchmark::benchmark regolith_warnings)

# Segmentation against synthetic phantoms: `ctest -L validation` (results in docs/segmentation.md).
add_executable(regolith_segmentation_validation segmentation_validation.cpp)
target_link_libraries(regolith_segmentation_validation PRIVATE regolith_preprocessing regolith_warnings)
add_test(NAME segmentation_validation COMMAND regolith_segmentation_validation)
set_tests_properties(segmentation_validation PROPERTIES LABELS validation TIMEOUT 1200)

# regolith's side of bench/compare-peers.sh (issue 7's cases B1/B2 against LIGGGHTS).
add_executable(regolith_peers peers_main.cpp columns.cpp beds.cpp liggghts_multisphere.cpp)
target_link_libraries(regolith_peers PRIVATE regolith_engine regolith_warnings)

# A plain step of B1 written for lone spheres alone, timed beside the engine's
# on the same specimen (docs/benchmarks.md, "A plain loop beside the engine").
add_executable(regolith_floor floor_main.cpp columns.cpp beds.cpp)
target_link_libraries(regolith_floor PRIVATE regolith_engine regolith_warnings)

# Benchmark smoke run (CI, label bench): every benchmark on its smallest case and
# the peer runner, on specimens settled for 2 ms only (REGOLITH_BENCH_QUICK), so
# it checks that they run, not what they measure.
add_test(NAME bench_smoke
         COMMAND regolith_bench "--benchmark_filter=tiles:1/|elements:3000/" --benchmark_min_time=0.001)
add_test(NAME bench_peers_smoke COMMAND regolith_peers run --kind spheres --elements 3000 --phase flowing --steps 20
                                        --threads 2)
add_test(NAME bench_peers_restitution COMMAND regolith_peers restitution)
# The plain step runs and does the engine's physics (it fails if the kinetic energies or contacts disagree).
add_test(NAME bench_floor_smoke COMMAND regolith_floor --elements 3000 --steps 16)
# The LAMMPS files of the clump column (B2) and a check of their consistency.
add_test(NAME bench_peers_lammps_files
         COMMAND sh -c "$<TARGET_FILE:regolith_peers> specimen --kind clumps10 --elements 3000 --lammps B2.data \
                        --rigid B2.rigid && python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_lammps_data.py B2.data B2.rigid 10")
# LIGGGHTS's multisphere templates of the same column, checked against its LAMMPS files.
add_test(NAME bench_peers_liggghts_templates
         COMMAND sh -c "$<TARGET_FILE:regolith_peers> specimen --kind clumps10 --elements 3000 --lammps B2m.data \
                        --rigid B2m.rigid --multisphere B2-multisphere && python3 \
                        ${CMAKE_CURRENT_SOURCE_DIR}/check_liggghts_templates.py B2m.data B2m.rigid B2-multisphere")
# --skin reaches the engine, changes the candidate pairs and no bit (compare-peers.sh's SKIN).
add_test(NAME bench_peers_skin COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_skin.py $<TARGET_FILE:regolith_peers>)
set_tests_properties(bench_smoke bench_peers_smoke bench_peers_restitution bench_floor_smoke bench_peers_lammps_files
                     bench_peers_liggghts_templates bench_peers_skin
                     PROPERTIES LABELS bench ENVIRONMENT REGOLITH_BENCH_QUICK=1 TIMEOUT 600
                                WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(bench_peers_smoke PROPERTIES DEPENDS bench_smoke)
