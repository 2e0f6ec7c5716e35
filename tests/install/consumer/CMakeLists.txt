# A project outside grangas using the installed C++ API (tests/install/test_install.sh).
# C++ only, as most consumers declare themselves: find_package(grangas) must not need C (the
# package finds HDF5 through pkg-config then); -DCONSUMER_LANGUAGES="C;CXX" tries FindHDF5's way.
cmake_minimum_required(VERSION 3.25)
if(NOT DEFINED CONSUMER_LANGUAGES)
  set(CONSUMER_LANGUAGES CXX)
endif()
project(grangas_consumer LANGUAGES ${CONSUMER_LANGUAGES})
find_package(grangas 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE grangas::grangas)
