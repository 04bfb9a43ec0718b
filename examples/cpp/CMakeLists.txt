# The C++ examples. Inside vsing's build tree tests/docs adds this directory and builds against the library
# targets; on its own it is a consumer project: cmake -S examples/cpp -B build -DCMAKE_PREFIX_PATH=<vsing prefix>.
cmake_minimum_required(VERSION 3.24)
project(vsing_examples CXX)
if(NOT TARGET vsing::core)
  find_package(vsing REQUIRED)
endif()
add_executable(vsing_example_minimal minimal.cpp)
target_compile_features(vsing_example_minimal PRIVATE cxx_std_17)
target_link_libraries(vsing_example_minimal PRIVATE vsing::core)
