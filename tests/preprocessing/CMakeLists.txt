# Tests of the preprocessing module: one executable per test_*.cpp here.
file(GLOB REGOLITH_PREP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source IN LISTS REGOLITH_PREP_TESTS)
  get_filename_component(name ${source} NAME_WE)
  add_executable(prep_${name} ${source})
  target_link_libraries(prep_${name} PRIVATE regolith::preprocessing GTest::gtest_main regolith_warnings)
  gtest_discover_tests(prep_${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endforeach()
