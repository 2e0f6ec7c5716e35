# grangas_measure: samplers of the data sets (speed distribution, Sonine coefficients, tail
# exponent, velocity correlations) and their accumulation; see docs/measurements.md.
include(${PROJECT_SOURCE_DIR}/cmake/GrangasFFTW.cmake)  # PkgConfig::FFTW3, grangas::fftw3_threads (+ FFTW3F)
find_package(Threads REQUIRED)
add_library(grangas_measure
  thermal.cpp
  speed_distribution.cpp
  sonine.cpp
  tail_fit.cpp
  fits.cpp
  pair_shells.cpp
  fft_grid.cpp
  shell_transform.cpp
  velocity_correlation.cpp
  sampler.cpp
  sampler_summary.cpp
  sampler_results.cpp
  sampler_state.cpp
  species_sampling.cpp
  cooling_observables.cpp
  fourier_modes.cpp
  blocking.cpp
)
target_link_libraries(grangas_measure
  PUBLIC grangas_core nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt grangas::fftw3_threads PkgConfig::FFTW3 grangas::fftw3f_threads PkgConfig::FFTW3F
          Threads::Threads
)
target_include_directories(grangas_measure PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
