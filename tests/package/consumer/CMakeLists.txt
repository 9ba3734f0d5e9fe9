# A project that uses orient::core and sets no C++ standard of its own (GCC 12 defaults to
# C++17): the package's orient::core requires C++20, and CMake gives it.
cmake_minimum_required(VERSION 3.25)
project(orient_consumer LANGUAGES CXX)
find_package(orient 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE orient::core)
