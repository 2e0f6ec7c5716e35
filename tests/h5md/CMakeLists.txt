# Tests of the trajectory formats (io/h5md, io/xyz_dump, io/trajectory_output) and of
# `grangas analyze`; test_mdanalysis.py checks the files with MDAnalysis (skipped without it).
grangas_add_test(test_h5md
  SOURCES test_h5md.cpp test_xyz_dump.cpp test_initial_state.cpp
  LIBS grangas_io ${HDF5_C_LIBRARIES})
target_include_directories(test_h5md PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})

grangas_add_test(test_species_formats
  SOURCES test_species_formats.cpp
  LIBS grangas_io grangas_engine ${HDF5_C_LIBRARIES})
target_include_directories(test_species_formats PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})

grangas_add_test(test_analyze
  SOURCES test_analyze.cpp
  LIBS grangas_run grangas_io grangas_measure ${HDF5_C_LIBRARIES})
target_include_directories(test_analyze PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(test_analyze PRIVATE GRANGAS_EXE="$<TARGET_FILE:grangas>")
add_dependencies(test_analyze grangas)

add_executable(h5md_fixture h5md_fixture.cpp)
target_link_libraries(h5md_fixture PRIVATE grangas_io)
target_include_directories(h5md_fixture PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
add_test(NAME h5md_mdanalysis
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_mdanalysis.py
                 $<TARGET_FILE:h5md_fixture>)
set_tests_properties(h5md_mdanalysis PROPERTIES LABELS ci SKIP_RETURN_CODE 77 TIMEOUT 300)
# A mixture's species as the readers' defaults see them: h5py (H5MD enumeration, mass,
# diameter), ASE (extended XYZ), MDAnalysis (LAMMPS dump types, grangas.trajectory.universe)
# and gsd (grangas.trajectory.write_gsd's HOOMD schema); needs the package, so the Python build.
if(GRANGAS_BUILD_PYTHON)
  add_test(NAME h5md_species_readers
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_species_readers.py
                   $<TARGET_FILE:h5md_fixture>)
  set(species_readers_env "PYTHONPATH=${PROJECT_SOURCE_DIR}/python:${GRANGAS_PYTHON_BUILD_DIR}"
      "PYTHONDONTWRITEBYTECODE=1" ${GRANGAS_SANITIZE_PYTHON_ENV})
  set_tests_properties(h5md_species_readers PROPERTIES LABELS ci TIMEOUT 300
                       ENVIRONMENT "${species_readers_env}")
endif()
