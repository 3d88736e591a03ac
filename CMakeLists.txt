cmake_minimum_required(VERSION 3.25)
project(regolith VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Image-based DEM of granular soils with rigid clumps of spheres")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(REGOLITH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(REGOLITH_BUILD_BENCH "Build the Google Benchmark suite" ON)
option(REGOLITH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

include(GNUInstallDirs)
include(cmake/Warnings.cmake)
include(cmake/Sanitizers.cmake)
include(cmake/Arch.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(TIFF REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(ZLIB REQUIRED)

add_subdirectory(preprocessing)
add_subdirectory(kernels)
add_subdirectory(engine)
add_subdirectory(apps)

if(REGOLITH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(REGOLITH_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(cmake/Install.cmake)
