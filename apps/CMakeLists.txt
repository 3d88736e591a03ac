# The `regolith` command-line tool.
add_executable(regolith regolith.cpp demo_command.cpp run_command.cpp)
target_link_libraries(regolith PRIVATE regolith_engine CLI11::CLI11 regolith_warnings)
