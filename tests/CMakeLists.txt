# GoogleTest physics suite: every test compares the engine with an analytical
# result (or a brute-force reference kept here). All tests carry the `unit`
# label, which is what the `asan` test preset runs.
find_package(GTest REQUIRED)
include(GoogleTest)

set(REGOLITH_TEST_TOPICS
    test_restitution
    test_rolling
    test_rotation
    test_energy
    test_periodic
    test_history
    test_determinism
    test_validation_errors
    test_neighbor_list
    test_clump_template
    test_grain_library_templates
    test_heap_profile
    test_collapse_scenario
    test_diagnosis_fit
    test_contact_terms
    test_skin_invariance
    test_spatial_order
    test_reduction
    test_clump_collision
    test_step_allocation
    test_wall_slot_list
    test_step_timings
    test_rotation_matrix
    test_row_sums
    test_pair_batch)

foreach(topic IN LISTS REGOLITH_TEST_TOPICS)
  add_executable(${topic} ${topic}.cpp)
  target_include_directories(${topic} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${topic} PRIVATE regolith::engine regolith_preprocessing GTest::gtest_main regolith_warnings)
  gtest_discover_tests(${topic} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endforeach()

# Tests of the scenario parser and the command-line tool.
add_subdirectory(app)
add_subdirectory(preprocessing)
