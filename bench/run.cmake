# Whole-process benchmark of `grangas run` (owner: speed): peak memory per particle at the
# paper's N = 477,500 with the default measurements. See docs/performance.md.
add_executable(bench_run ${CMAKE_CURRENT_LIST_DIR}/bench_run.cpp)
target_compile_definitions(bench_run PRIVATE GRANGAS_EXE="$<TARGET_FILE:grangas>")
add_dependencies(bench_run grangas)
