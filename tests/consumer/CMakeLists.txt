# A project outside isbs that uses the installed package (tests/consumer_builds.sh).
cmake_minimum_required(VERSION 3.25)
project(isbs_consumer LANGUAGES CXX)
find_package(isbs REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE isbs::core)
