add_executable(regolith regolith.cpp)
