# Tests of the scenario parser and of the regolith tool as a user runs it.
add_executable(test_run_scenario test_run_scenario.cpp)
target_link_libraries(test_run_scenario PRIVATE regolith::engine GTest::gtest_main regolith_warnings)
gtest_discover_tests(test_run_scenario PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(test_cli test_cli.cpp)
target_link_libraries(test_cli PRIVATE GTest::gtest_main regolith_warnings)
target_compile_definitions(test_cli PRIVATE REGOLITH_EXE="$<TARGET_FILE:regolith>"
                                            REGOLITH_EXAMPLES="${PROJECT_SOURCE_DIR}/docs/examples")
add_dependencies(test_cli regolith)
gtest_discover_tests(test_cli PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(test_collapse_cli test_collapse_cli.cpp)
target_link_libraries(test_collapse_cli PRIVATE GTest::gtest_main regolith_warnings)
target_compile_definitions(test_collapse_cli PRIVATE REGOLITH_EXE="$<TARGET_FILE:regolith>")
add_dependencies(test_collapse_cli regolith)
gtest_discover_tests(test_collapse_cli PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(test_diagnose_cli test_diagnose_cli.cpp)
target_link_libraries(test_diagnose_cli PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json regolith_warnings)
target_compile_definitions(test_diagnose_cli PRIVATE REGOLITH_EXE="$<TARGET_FILE:regolith>")
add_dependencies(test_diagnose_cli regolith)
gtest_discover_tests(test_diagnose_cli PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Diagnoses of data with a hidden effect: minutes, so behind their own label.
add_executable(test_diagnose_hidden test_diagnose_hidden.cpp)
target_link_libraries(test_diagnose_hidden PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json regolith_warnings)
target_compile_definitions(test_diagnose_hidden PRIVATE REGOLITH_EXE="$<TARGET_FILE:regolith>")
add_dependencies(test_diagnose_hidden regolith)
gtest_discover_tests(test_diagnose_hidden PROPERTIES LABELS diagnosis DISCOVERY_TIMEOUT 60 TIMEOUT 5400)
