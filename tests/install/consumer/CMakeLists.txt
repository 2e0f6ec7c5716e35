# A project outside grangas using the installed C++ API (tests/install/test_install.sh).
cmake_minimum_required(VERSION 3.25)
project(grangas_consumer LANGUAGES C CXX)
find_package(grangas 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE grangas::grangas)
