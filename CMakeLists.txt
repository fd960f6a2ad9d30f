cmake_minimum_required(VERSION 3.25)
project(isbs VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Fault-injection and reliability analysis of the integrated self-powered brake system")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(cmake/CompilerOptions.cmake)
include(cmake/Version.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)

add_subdirectory(core)
add_subdirectory(faults)
add_subdirectory(cli)

option(ISBS_BUILD_TESTS "Build the test suite" ON)
option(ISBS_BUILD_BENCH "Build the Google Benchmark programs" ON)
if(ISBS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ISBS_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
