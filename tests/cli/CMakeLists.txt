# End-to-end tests of the `grangas` executable: exit codes, one-line errors, no damage.
grangas_add_test(test_cli SOURCES test_cli.cpp test_cli_initial.cpp test_cli_limits.cpp test_cli_memory.cpp
                          test_cli_mixture.cpp test_cli_species_files.cpp
                 LIBS grangas_io grangas_run)
target_compile_definitions(test_cli PRIVATE GRANGAS_EXE="$<TARGET_FILE:grangas>"
                                            GRANGAS_PROJECT_VERSION="${PROJECT_VERSION}"
                                            GRANGAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli grangas)
