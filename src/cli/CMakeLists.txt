# The `grangas` executable: one command_<name>.cpp per subcommand (see command.hpp).
add_executable(grangas
  main.cpp
  command_run.cpp
  command_sweep.cpp
  command_theory.cpp
  command_figures.cpp
  command_reproduce.cpp
  command_analyze.cpp
  command_dsmc.cpp
)
target_compile_definitions(grangas PRIVATE GRANGAS_PYTHON_EXECUTABLE="${Python3_EXECUTABLE}")
# Where `grangas figures` / `reproduce` find python/grangas_plots and examples/ in the source tree.
target_compile_definitions(grangas PRIVATE GRANGAS_PYTHON_SOURCE_DIR="${PROJECT_SOURCE_DIR}/python"
                                           GRANGAS_EXAMPLES_SOURCE_DIR="${PROJECT_SOURCE_DIR}/examples")
# The interpreter of the figures and where they find the package grangas (cli/python_package.hpp).
target_compile_definitions(grangas PRIVATE
  GRANGAS_PYTHON_INSTALL_DIR="${GRANGAS_PYTHON_INSTALL_DIR}"
  GRANGAS_PYTHON_BUILD_DIR="${PROJECT_BINARY_DIR}/python")
target_link_libraries(grangas PRIVATE grangas_sweep grangas_io grangas_run grangas_theory CLI11::CLI11 fmt::fmt)
target_link_libraries(grangas PRIVATE grangas_dsmc)
# The MPI plugin is loaded at run time only; build it with the executable (src/sweep).
if(TARGET grangas_mpi)
  add_dependencies(grangas grangas_mpi)
endif()
