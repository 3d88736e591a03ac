# A program that embeds regolith as a solver backend through its installed CMake
# package. Configure with -DCMAKE_PREFIX_PATH=<regolith install prefix>.
cmake_minimum_required(VERSION 3.25)
project(regolith_embed_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(regolith REQUIRED)
add_executable(bouncing_clump main.cpp)
target_link_libraries(bouncing_clump PRIVATE regolith::engine)
