# The `regolith` command-line tool.
add_executable(regolith regolith.cpp demo_command.cpp run_command.cpp segment_command.cpp phantom_command.cpp clump_command.cpp plots.cpp
               collapse_job.cpp collapse_command.cpp sweep_command.cpp diagnose_command.cpp)
target_link_libraries(regolith PRIVATE regolith_engine regolith_preprocessing CLI11::CLI11 nlohmann_json::nlohmann_json
                                       regolith_warnings)
target_compile_definitions(regolith PRIVATE
  REGOLITH_SOURCE_SCRIPT_DIR="${PROJECT_SOURCE_DIR}/scripts"
  REGOLITH_INSTALLED_SCRIPT_DIR="${CMAKE_INSTALL_FULL_DATADIR}/regolith/scripts")
install(FILES ${PROJECT_SOURCE_DIR}/scripts/plot_common.py ${PROJECT_SOURCE_DIR}/scripts/plot_segmentation.py
              ${PROJECT_SOURCE_DIR}/scripts/plot_clumps.py
              ${PROJECT_SOURCE_DIR}/scripts/plot_collapse.py ${PROJECT_SOURCE_DIR}/scripts/plot_sweep.py
              ${PROJECT_SOURCE_DIR}/scripts/plot_diagnosis.py DESTINATION ${CMAKE_INSTALL_DATADIR}/regolith/scripts)
