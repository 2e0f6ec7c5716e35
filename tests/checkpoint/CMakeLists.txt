# Checkpoints: the format (round trip, corruption, truncation, fallback to the previous file),
# sampler state, and whole runs stopped by SIGTERM / SIGKILL and resumed bit for bit.
grangas_add_test(test_checkpoint_format SOURCES test_checkpoint_format.cpp LIBS grangas_run)
grangas_add_test(test_resume SOURCES test_resume.cpp LIBS grangas_run ${HDF5_C_LIBRARIES})
target_include_directories(test_resume PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(test_resume PRIVATE GRANGAS_EXE="$<TARGET_FILE:grangas>")
add_dependencies(test_resume grangas)
grangas_add_test(test_stop_anywhere SOURCES test_stop_anywhere.cpp LIBS grangas_run ${HDF5_C_LIBRARIES})
target_include_directories(test_stop_anywhere PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(test_stop_anywhere PRIVATE GRANGAS_EXE="$<TARGET_FILE:grangas>")
add_dependencies(test_stop_anywhere grangas)
grangas_add_test(test_locks SOURCES test_locks.cpp LIBS grangas_run ${HDF5_C_LIBRARIES})
target_include_directories(test_locks PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(test_locks PRIVATE GRANGAS_EXE="$<TARGET_FILE:grangas>")
add_dependencies(test_locks grangas)
grangas_add_test(test_checkpoint_meaning SOURCES test_checkpoint_meaning.cpp LIBS grangas_run ${HDF5_C_LIBRARIES})
target_include_directories(test_checkpoint_meaning PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(test_checkpoint_meaning PRIVATE GRANGAS_EXE="$<TARGET_FILE:grangas>")
add_dependencies(test_checkpoint_meaning grangas)
grangas_add_test(test_full_disk SOURCES test_full_disk.cpp LIBS grangas_run ${HDF5_C_LIBRARIES})
target_include_directories(test_full_disk PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(test_full_disk PRIVATE GRANGAS_EXE="$<TARGET_FILE:grangas>")
add_dependencies(test_full_disk grangas)
# The writers on a full disk without root: the shim is preloaded into the grangas processes and
# linked into the test itself (its definitions of write, pwrite, ... take precedence in-process).
grangas_add_test(test_full_disk_writers
                 SOURCES test_full_disk_writers.cpp ${PROJECT_SOURCE_DIR}/tests/util/full_disk_shim.cpp
                 LIBS grangas_run ${HDF5_C_LIBRARIES} ${CMAKE_DL_LIBS})
target_include_directories(test_full_disk_writers PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(test_full_disk_writers PRIVATE GRANGAS_EXE="$<TARGET_FILE:grangas>"
                           GRANGAS_FULL_DISK_SHIM="$<TARGET_FILE:grangas_full_disk>")
target_link_options(test_full_disk_writers PRIVATE -rdynamic)
add_dependencies(test_full_disk_writers grangas grangas_full_disk)
