# grangas_io: config parsing, atomic file writes, progress reporting (and, later, HDF5 results).

# --- config / atomic file / progress (owner: io) ---
set(GRANGAS_IO_SOURCES
  atomic_file.cpp
  config.cpp
  config_checks.cpp
  config_json.cpp
  config_reader.cpp
  config_schema.cpp
  config_species.cpp
  config_tables.cpp
  config_toml.cpp
  error_text.cpp
  particle_check.cpp
  progress.cpp
  run_dir_lock.cpp
)
# --- results (owner: results_h5): append sources here, e.g. list(APPEND GRANGAS_IO_SOURCES results_h5.cpp) ---
list(APPEND GRANGAS_IO_SOURCES results_h5.cpp h5_file.cpp)

add_library(grangas_io ${GRANGAS_IO_SOURCES})
target_link_libraries(grangas_io
  PUBLIC grangas_core fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus)
# results.h5 writer (owner: results_h5)
target_include_directories(grangas_io PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
# Imported targets, not ${HDF5_C_LIBRARIES}: the installed package then names hdf5::hdf5 and
# finds it on the consumer's machine (cmake/grangasConfig.cmake.in).
target_link_libraries(grangas_io PRIVATE hdf5::hdf5_hl hdf5::hdf5)
# --- trajectories (owner: h5md): H5MD writer/reader, extended XYZ / LAMMPS dumps, the run's output ---
target_sources(grangas_io PRIVATE h5md.cpp h5md_reader.cpp h5_ids.cpp xyz_dump.cpp
                                  initial_state_file.cpp initial_species.cpp final_state.cpp
                                  trajectory_output.cpp)
# Provenance (io/build_info.hpp): regenerated on every build, rewritten only when it changes.
set(GRANGAS_BUILD_INFO_CPP ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
add_custom_target(grangas_build_info
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${GRANGAS_BUILD_INFO_CPP}
          -DVERSION=${PROJECT_VERSION}
          "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
          -DBUILD_TYPE=$<CONFIG> -P ${PROJECT_SOURCE_DIR}/cmake/GrangasBuildInfo.cmake
  BYPRODUCTS ${GRANGAS_BUILD_INFO_CPP}
  COMMENT "grangas build info (version, commit)" VERBATIM)
target_sources(grangas_io PRIVATE ${GRANGAS_BUILD_INFO_CPP})
add_dependencies(grangas_io grangas_build_info)
