# Sweeps: the sweep file, point names and checks, the table; whole sweeps of the binary,
# serial and under mpirun, interrupted and continued, with a failing point; --slurm.
grangas_add_test(test_sweep_spec SOURCES test_sweep_spec.cpp LIBS grangas_sweep)
# mpirun refuses to start as root (CI runs as root) without these; --oversubscribe is in the test.
grangas_add_test(test_sweep_run SOURCES test_sweep_run.cpp LIBS grangas_run ${HDF5_C_LIBRARIES}
                 ENVIRONMENT OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
                             ${GRANGAS_SANITIZE_MPI_ENV})  # asan preset: Open MPI's leaks
target_include_directories(test_sweep_run PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(test_sweep_run PRIVATE GRANGAS_EXE="$<TARGET_FILE:grangas>")
add_dependencies(test_sweep_run grangas)
# The method axis: DSMC points beside MD ones, serial, -j 2, Slurm tasks and mpirun.
grangas_add_test(test_sweep_method SOURCES test_sweep_method.cpp LIBS grangas_run ${HDF5_C_LIBRARIES}
                 ENVIRONMENT OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
                             ${GRANGAS_SANITIZE_MPI_ENV})
target_include_directories(test_sweep_method PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(test_sweep_method PRIVATE GRANGAS_EXE="$<TARGET_FILE:grangas>")
add_dependencies(test_sweep_method grangas)
# Every protocol on every path: cooling points serial, -j 2, mpirun and Slurm; a rerun retries.
grangas_add_test(test_sweep_protocols SOURCES test_sweep_protocols.cpp LIBS grangas_run
                 ${HDF5_C_LIBRARIES}
                 ENVIRONMENT OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
                             ${GRANGAS_SANITIZE_MPI_ENV})
target_include_directories(test_sweep_protocols PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(test_sweep_protocols PRIVATE GRANGAS_EXE="$<TARGET_FILE:grangas>")
add_dependencies(test_sweep_protocols grangas)
