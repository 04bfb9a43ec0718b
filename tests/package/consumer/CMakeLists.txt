# Consumer of an installed vsing (tests/package): find_package(vsing) and link several of its targets.
cmake_minimum_required(VERSION 3.24)
project(consumer CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(vsing REQUIRED)
add_executable(c main.cpp)
target_link_libraries(c PRIVATE vsing::core vsing::reconstruct vsing::temporal vsing::validate)
