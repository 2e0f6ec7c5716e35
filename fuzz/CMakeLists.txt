# libFuzzer targets for the readers of untrusted files: the run config (TOML), the sweep
# file and the checkpoint reader. A separate small project, built with clang:
#   CXX=clang++ cmake -S fuzz -B build-fuzz -G Ninja && cmake --build build-fuzz
# scripts/fuzz.sh builds, seeds and runs them (docs/restart.md).
cmake_minimum_required(VERSION 3.22)
project(grangas_fuzz LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
find_package(tomlplusplus REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
include(${CMAKE_CURRENT_SOURCE_DIR}/../cmake/GrangasFFTW.cmake)  # the build's FFTW targets
find_package(Threads REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C HL)

set(SRC ${CMAKE_CURRENT_SOURCE_DIR}/../src)
set(SAN -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -ffp-contract=off)
add_link_options(-fsanitize=address,undefined)

# What the targets parse: the config reader, the sweep file and the checkpoint format.
add_library(fuzz_parsers STATIC
  ${SRC}/io/config.cpp ${SRC}/io/config_checks.cpp ${SRC}/io/config_json.cpp
  ${SRC}/io/config_reader.cpp ${SRC}/io/config_schema.cpp ${SRC}/io/config_tables.cpp
  ${SRC}/io/config_toml.cpp ${SRC}/io/config_species.cpp
  ${SRC}/io/atomic_file.cpp ${SRC}/run/checkpoint.cpp
  # system.initial: the config reader takes N and the box from an H5MD / extended-XYZ file
  ${SRC}/io/initial_state_file.cpp ${SRC}/io/h5md_reader.cpp ${SRC}/io/h5_file.cpp
  ${SRC}/io/h5_ids.cpp ${SRC}/io/error_text.cpp ${SRC}/io/particle_check.cpp
  ${SRC}/io/initial_species.cpp)
target_compile_options(fuzz_parsers PRIVATE -fsanitize=fuzzer-no-link)
target_include_directories(fuzz_parsers PUBLIC ${SRC} PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_link_libraries(fuzz_parsers PUBLIC tomlplusplus::tomlplusplus fmt::fmt
                                          nlohmann_json::nlohmann_json ${HDF5_C_LIBRARIES}
                                          ${HDF5_C_HL_LIBRARIES})
# The checkpoint meaning checks and the sweep file's per-point validation: the plan and its
# checks, the engine (its state decoder) and the sampler.
file(GLOB CHECK_SRC ${SRC}/engine/*.cpp ${SRC}/forcing/*.cpp ${SRC}/measure/*.cpp
     ${SRC}/theory/*.cpp)
add_library(fuzz_checks STATIC ${CHECK_SRC} ${SRC}/run/plan.cpp ${SRC}/run/replica_seed.cpp
                               ${SRC}/run/checkpoint_checks.cpp
                               ${SRC}/run/plan_checks.cpp ${SRC}/run/memory_estimate.cpp
                               ${SRC}/sweep/sweep_spec.cpp
                               ${SRC}/run/checkpoint_checks_counters.cpp
                               ${SRC}/run/start_state.cpp ${SRC}/run/mixture.cpp)
target_compile_options(fuzz_checks PRIVATE -fsanitize=fuzzer-no-link)
target_include_directories(fuzz_checks PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_link_libraries(fuzz_checks PUBLIC fuzz_parsers grangas::fftw3_threads PkgConfig::FFTW3
                                         grangas::fftw3f_threads PkgConfig::FFTW3F Threads::Threads)

foreach(target fuzz_config fuzz_sweep fuzz_checkpoint)
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE ${SAN})
  target_link_options(${target} PRIVATE ${SAN})
  target_link_libraries(${target} PRIVATE fuzz_parsers)
endforeach()
target_link_libraries(fuzz_checkpoint PRIVATE fuzz_checks)
target_link_libraries(fuzz_sweep PRIVATE fuzz_checks)
