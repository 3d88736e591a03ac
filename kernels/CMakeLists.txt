# Contact detection and force loops: no I/O, plain spans in, slots out.
add_library(regolith_kernels neighbor_list.cpp element_search.cpp clump_search.cpp
  wall_slot_list.cpp)
add_library(regolith::kernels ALIAS regolith_kernels)
target_include_directories(regolith_kernels PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/regolith>)
target_link_libraries(regolith_kernels PUBLIC Eigen3::Eigen TBB::tbb PRIVATE $<BUILD_INTERFACE:regolith_warnings>)
set_target_properties(regolith_kernels PROPERTIES POSITION_INDEPENDENT_CODE ON)
