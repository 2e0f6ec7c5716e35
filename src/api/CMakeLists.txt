# The public C++ API (docs/cpp_api.md): one target `grangas::grangas` linking the component
# static libraries, the public headers installed under include/ with their paths, and the CMake
# package grangasConfig.cmake so that consumers write find_package(grangas). The CLI, sweep and
# the headers used only inside .cpp files (io/h5*, checkpoint, ...) stay private.
include(CMakePackageConfigHelpers)
add_library(grangas_api INTERFACE)
add_library(grangas::grangas ALIAS grangas_api)
set_target_properties(grangas_api PROPERTIES EXPORT_NAME grangas)
set(GRANGAS_API_COMPONENTS grangas_core grangas_theory grangas_forcing grangas_engine
                           grangas_measure grangas_io grangas_run grangas_dsmc)
target_link_libraries(grangas_api INTERFACE ${GRANGAS_API_COMPONENTS})
target_compile_features(grangas_api INTERFACE cxx_std_20)

# Public headers: each directory's API and everything it includes (closure of engine/engine.hpp,
# run/run.hpp, io/config.hpp, dsmc/*.hpp, ...); io/config.hpp includes no other io header.
set(GRANGAS_PUBLIC_HEADERS
  core/byte_codec.hpp core/errors.hpp core/exit_codes.hpp core/random.hpp core/snapshot.hpp
  core/vec3.hpp core/worker_pool.hpp core/ziggurat.hpp
  theory/enskog.hpp theory/report.hpp theory/sonine_a3.hpp theory/sonine_polynomials.hpp
  theory/sonine_theory.hpp theory/hcs.hpp theory/mixture.hpp
  forcing/white_noise.hpp
  engine/engine.hpp engine/batch_copy.hpp engine/cell_grid.hpp engine/event_tree.hpp
  engine/huge_alloc.hpp engine/near_list.hpp engine/species.hpp
  engine/particle.hpp engine/initial_state.hpp
  measure/fft_grid.hpp measure/fits.hpp measure/linear_solve.hpp measure/measure_params.hpp
  measure/pair_shells.hpp measure/result_set.hpp measure/sampler.hpp measure/sampler_state.hpp
  measure/shell_transform.hpp measure/shells.hpp measure/sonine.hpp measure/species_sampling.hpp
  measure/speed_distribution.hpp measure/stats.hpp measure/tail_fit.hpp measure/thermal.hpp
  measure/velocity_correlation.hpp measure/cooling_observables.hpp
  run/run.hpp run/analyze.hpp run/equilibrate.hpp run/plan.hpp run/pool.hpp
  run/replica_state.hpp run/thermo.hpp
  dsmc/collide.hpp dsmc/mixture.hpp dsmc/noise.hpp dsmc/plan.hpp dsmc/run_dsmc.hpp dsmc/simulate.hpp
  dsmc/solver.hpp
  io/config.hpp
  grangas/grangas.hpp
)
foreach(h IN LISTS GRANGAS_PUBLIC_HEADERS)
  get_filename_component(dir ${h} DIRECTORY)
  install(FILES ${PROJECT_SOURCE_DIR}/src/${h} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${dir})
endforeach()

set(GRANGAS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/grangas)
install(TARGETS grangas_api ${GRANGAS_API_COMPONENTS} EXPORT grangasTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT grangasTargets NAMESPACE grangas:: DESTINATION ${GRANGAS_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/grangasConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/grangasConfig.cmake
                              INSTALL_DESTINATION ${GRANGAS_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/grangasConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/grangasConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/grangasConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/GrangasFFTW.cmake
              ${PROJECT_SOURCE_DIR}/cmake/GrangasHDF5.cmake
        DESTINATION ${GRANGAS_CMAKE_DIR})

# The C++ API reference documents exactly these headers: Doxygen's configuration is generated
# here from the list above, and the ctest `docs.api` (tests/docs) runs it with warnings as errors.
list(TRANSFORM GRANGAS_PUBLIC_HEADERS PREPEND ${PROJECT_SOURCE_DIR}/src/ OUTPUT_VARIABLE api_paths)
list(JOIN api_paths " " GRANGAS_DOXYGEN_INPUT)
configure_file(${PROJECT_SOURCE_DIR}/docs/api/Doxyfile.in ${PROJECT_BINARY_DIR}/docs/api/Doxyfile
               @ONLY)
