# Atomic output files, shared by the engine and the preprocessing module.
add_library(regolith_atomic_file atomic_file.cpp)
target_include_directories(regolith_atomic_file PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/regolith>)
target_link_libraries(regolith_atomic_file PRIVATE $<BUILD_INTERFACE:regolith_warnings>)
set_target_properties(regolith_atomic_file PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME atomic_file)

# State, integration and the Simulation that composes them; the public library.
add_library(regolith_engine clump_template.cpp stability.cpp integrator.cpp simulation.cpp simulation_state.cpp
            particle_csv.cpp scenario_keys.cpp run_scenario.cpp lattice_fill.cpp grain_library_templates.cpp
            collapse_scenario.cpp collapse_specimen.cpp random_placement.cpp heap_profile.cpp
            checkpoint.cpp snapshot_writer.cpp collapse_run.cpp diagnosis_fit.cpp memory_use.cpp
            spatial_order.cpp)
add_library(regolith::engine ALIAS regolith_engine)
target_include_directories(regolith_engine PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/regolith>)
target_link_libraries(regolith_engine PUBLIC regolith_kernels regolith_atomic_file Eigen3::Eigen TBB::tbb
                      PRIVATE tomlplusplus::tomlplusplus regolith_preprocessing $<BUILD_INTERFACE:regolith_warnings>)
set_target_properties(regolith_engine PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME engine)
set_target_properties(regolith_kernels PROPERTIES EXPORT_NAME kernels)
