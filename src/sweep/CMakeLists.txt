# grangas_sweep: sweep files, the sweep table, the Slurm array script, and running the
# replicas of runs and sweeps over MPI ranks (docs/sweep.md).
find_package(Threads REQUIRED)
add_library(grangas_sweep
  sweep_spec.cpp
  sweep_table.cpp
  point_run.cpp
  sweep.cpp
  slurm.cpp
  mpi_transport.cpp
  mpi_schedule.cpp
  mpi_run.cpp
)
target_link_libraries(grangas_sweep
  PUBLIC grangas_run grangas_dsmc grangas_io fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus ${HDF5_C_LIBRARIES} ${CMAKE_DL_LIBS} Threads::Threads)
target_include_directories(grangas_sweep PUBLIC ${PROJECT_SOURCE_DIR}/src
                                         PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})

# The MPI plugin: a small shared library that grangas dlopen()s only under mpirun, so the
# executable itself never links MPI and runs on machines without it (sweep/mpi_api.h).
find_package(MPI COMPONENTS C QUIET)
if(MPI_C_FOUND)
  add_library(grangas_mpi MODULE mpi_plugin.cpp)
  target_link_libraries(grangas_mpi PRIVATE MPI::MPI_C)
  # The C API only: no MPI C++ bindings (they would need libmpi_cxx at load time).
  target_compile_definitions(grangas_mpi PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
  target_include_directories(grangas_mpi PRIVATE ${PROJECT_SOURCE_DIR}/src)
  # Next to the grangas executable, where it looks first.
  set_target_properties(grangas_mpi PROPERTIES PREFIX "lib" OUTPUT_NAME grangas_mpi
                        LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/src/cli)
  set(GRANGAS_HAVE_MPI_PLUGIN ON CACHE INTERNAL "the MPI plugin is built")
else()
  message(STATUS "MPI not found: grangas is built without its MPI plugin (no mpirun sweeps)")
  set(GRANGAS_HAVE_MPI_PLUGIN OFF CACHE INTERNAL "the MPI plugin is built")
endif()
