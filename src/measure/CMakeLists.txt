# grangas_measure: samplers of the data sets (speed distribution, Sonine coefficients, tail
# exponent, velocity correlations) and their accumulation; see docs/measurements.md.
find_library(GRANGAS_FFTW3_THREADS fftw3_threads REQUIRED)
# Single precision (the FFT grid's default storage): part of Debian's libfftw3-dev as well.
find_library(GRANGAS_FFTW3F fftw3f REQUIRED)
find_library(GRANGAS_FFTW3F_THREADS fftw3f_threads REQUIRED)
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
  cooling_observables.cpp
  blocking.cpp
)
target_link_libraries(grangas_measure
  PUBLIC grangas_core nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt ${GRANGAS_FFTW3_THREADS} PkgConfig::FFTW3 ${GRANGAS_FFTW3F_THREADS} ${GRANGAS_FFTW3F}
          Threads::Threads
)
target_include_directories(grangas_measure PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
