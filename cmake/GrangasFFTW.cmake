# cmake/GrangasFFTW.cmake — FFTW 3 (double, and single for the FFT grid's storage) and their
# threads libraries as imported targets: PkgConfig::FFTW3 / PkgConfig::FFTW3F (pkg-config's
# fftw3, fftw3f) and grangas::fftw3_threads / grangas::fftw3f_threads (which pkg-config does not
# list). Included by the build (src/measure) and by the installed
# grangasConfig.cmake alike, so the exported link interface names these targets and the
# consumer's machine resolves them, instead of absolute paths of the build machine.
if(NOT TARGET PkgConfig::FFTW3)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
endif()
if(NOT TARGET grangas::fftw3_threads)
  find_library(GRANGAS_FFTW3_THREADS fftw3_threads REQUIRED HINTS ${FFTW3_LIBRARY_DIRS})
  add_library(grangas::fftw3_threads UNKNOWN IMPORTED GLOBAL)
  set_target_properties(grangas::fftw3_threads PROPERTIES
    IMPORTED_LOCATION "${GRANGAS_FFTW3_THREADS}" INTERFACE_LINK_LIBRARIES PkgConfig::FFTW3)
endif()
if(NOT TARGET PkgConfig::FFTW3F)
  pkg_check_modules(FFTW3F REQUIRED IMPORTED_TARGET fftw3f)
endif()
if(NOT TARGET grangas::fftw3f_threads)
  find_library(GRANGAS_FFTW3F_THREADS fftw3f_threads REQUIRED HINTS ${FFTW3F_LIBRARY_DIRS})
  add_library(grangas::fftw3f_threads UNKNOWN IMPORTED GLOBAL)
  set_target_properties(grangas::fftw3f_threads PROPERTIES
    IMPORTED_LOCATION "${GRANGAS_FFTW3F_THREADS}" INTERFACE_LINK_LIBRARIES PkgConfig::FFTW3F)
endif()
