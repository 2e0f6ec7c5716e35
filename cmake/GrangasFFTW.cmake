# cmake/GrangasFFTW.cmake — FFTW 3 (double, and single for the FFT grid's storage) and their
# threads libraries as imported targets: PkgConfig::FFTW3 / PkgConfig::FFTW3F (pkg-config's
# fftw3, fftw3f) and grangas::fftw3_threads / grangas::fftw3f_threads (which pkg-config does not
# list). Included by the build (src/measure) and by the installed
# grangasConfig.cmake alike, so the exported link interface names these targets and the
# consumer's machine resolves them, instead of absolute paths of the build machine.
find_package(PkgConfig REQUIRED)
foreach(prec "" "f")  # "" = double, "f" = single
  string(TOUPPER "FFTW3${prec}" pc)
  if(NOT TARGET PkgConfig::${pc})
    pkg_check_modules(${pc} REQUIRED IMPORTED_TARGET fftw3${prec})
  endif()
  if(NOT TARGET grangas::fftw3${prec}_threads)
    find_library(GRANGAS_${pc}_THREADS fftw3${prec}_threads REQUIRED HINTS ${${pc}_LIBRARY_DIRS})
    add_library(grangas::fftw3${prec}_threads UNKNOWN IMPORTED GLOBAL)
    set_target_properties(grangas::fftw3${prec}_threads PROPERTIES
      IMPORTED_LOCATION "${GRANGAS_${pc}_THREADS}" INTERFACE_LINK_LIBRARIES PkgConfig::${pc})
  endif()
endforeach()
