# Micro-CT preprocessing: volume I/O, segmentation of grains, shape statistics,
# clump fitting. Independent of the engine (it links none of it).

file(GLOB REGOLITH_PREP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(regolith_preprocessing ${REGOLITH_PREP_SOURCES})
add_library(regolith::preprocessing ALIAS regolith_preprocessing)
target_include_directories(regolith_preprocessing PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/regolith>)
target_include_directories(regolith_preprocessing PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(regolith_preprocessing
  PUBLIC TBB::tbb Eigen3::Eigen regolith_atomic_file
  PRIVATE TIFF::TIFF ${HDF5_C_LIBRARIES} ZLIB::ZLIB nlohmann_json::nlohmann_json $<BUILD_INTERFACE:regolith_warnings>)
set_target_properties(regolith_preprocessing PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME preprocessing)
