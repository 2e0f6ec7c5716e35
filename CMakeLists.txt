cmake_minimum_required(VERSION 3.25)  # find_program VALIDATOR; Debian 12 has 3.25.1
project(grangas VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# Bit-for-bit reproducibility: no fast-math, no FMA contraction, no -march=native.
add_compile_options(-Wall -Wextra -ffp-contract=off)
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
include(cmake/GrangasSanitize.cmake)  # GRANGAS_SANITIZE: the asan preset

option(GRANGAS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GRANGAS_BUILD_BENCH "Build the benchmarks" ON)
option(GRANGAS_BUILD_PYTHON "Build the Python package grangas (pybind11)" ON)
if(GRANGAS_BUILD_PYTHON)
  # The static libraries also go into the Python module. Without semantic interposition -fPIC
  # keeps the inlining of -fPIE, so the executables run the same code (docs/python.md).
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C HL)
# The Python interpreter of `grangas figures` / `reproduce`, the bindings and the Python tests,
# and where the installed package goes: cmake/GrangasPython.cmake (included below).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)

include(GNUInstallDirs)
include(cmake/GrangasPython.cmake)
add_subdirectory(src)
if(GRANGAS_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# `cmake --install build` (default prefix /usr/local): bin/grangas, the MPI plugin in
# lib/grangas (where the executable looks for it), and share/grangas/{python,examples}, which the
# CLI finds relative to its own executable (../share/grangas), so it works from any directory.
install(TARGETS grangas RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET grangas_mpi)
  install(TARGETS grangas_mpi LIBRARY DESTINATION lib/grangas)
endif()
install(DIRECTORY python/grangas_plots DESTINATION share/grangas/python
        PATTERN "__pycache__" EXCLUDE PATTERN "*.pyc" EXCLUDE)
install(DIRECTORY examples/ DESTINATION share/grangas/examples)
if(GRANGAS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(GRANGAS_BUILD_BENCH)
  add_subdirectory(bench)
endif()
