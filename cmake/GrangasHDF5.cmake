# cmake/GrangasHDF5.cmake — the HDF5 C libraries as the imported targets hdf5::hdf5 and
# hdf5::hdf5_hl that the installed static libraries link (included by grangasConfig.cmake).
# FindHDF5 needs the C language (it asks the C compiler wrapper and refuses otherwise), so a
# consumer declared `LANGUAGES CXX` gets them from pkg-config's hdf5 instead, with libhdf5_hl
# found beside libhdf5: only libraries to link, since no installed header includes hdf5.h.
if(TARGET hdf5::hdf5 AND TARGET hdf5::hdf5_hl)
  return()
endif()
get_property(_grangas_languages GLOBAL PROPERTY ENABLED_LANGUAGES)
if("C" IN_LIST _grangas_languages)
  find_dependency(HDF5 COMPONENTS C HL)
  return()
endif()
find_dependency(PkgConfig)
pkg_check_modules(GRANGAS_HDF5 QUIET IMPORTED_TARGET hdf5)
if(NOT GRANGAS_HDF5_FOUND)
  set(grangas_FOUND FALSE)
  set(grangas_NOT_FOUND_MESSAGE "grangas needs the HDF5 C library: pkg-config finds no hdf5 "
      "(install libhdf5-dev), or enable the C language before find_package(grangas) so that "
      "FindHDF5 can look")
  return()
endif()
find_library(GRANGAS_HDF5_HL NAMES hdf5_hl hdf5_serial_hl HINTS ${GRANGAS_HDF5_LIBRARY_DIRS})
if(NOT GRANGAS_HDF5_HL)
  set(grangas_FOUND FALSE)
  set(grangas_NOT_FOUND_MESSAGE "grangas needs libhdf5_hl beside the libhdf5 of pkg-config's "
      "hdf5 (${GRANGAS_HDF5_LIBRARY_DIRS})")
  return()
endif()
add_library(hdf5::hdf5 INTERFACE IMPORTED)
set_target_properties(hdf5::hdf5 PROPERTIES INTERFACE_LINK_LIBRARIES PkgConfig::GRANGAS_HDF5)
add_library(hdf5::hdf5_hl UNKNOWN IMPORTED)
set_target_properties(hdf5::hdf5_hl PROPERTIES IMPORTED_LOCATION "${GRANGAS_HDF5_HL}"
                                               INTERFACE_LINK_LIBRARIES hdf5::hdf5)
