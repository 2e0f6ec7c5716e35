# Whole-process benchmark of `grangas run` (owner: speed): peak memory per particle at the
# paper's N = 477,500 with the default measurements. See docs/performance.md.
add_executable(bench_run ${CMAKE_CURRENT_LIST_DIR}/bench_run.cpp)
target_compile_definitions(bench_run PRIVATE GRANGAS_EXE="$<TARGET_FILE:grangas>")
add_dependencies(bench_run grangas)
# bench_run N --python: the same run through grangas.run (the build's Python package).
if(GRANGAS_BUILD_PYTHON)
  target_compile_definitions(bench_run PRIVATE GRANGAS_PYTHON="${Python3_EXECUTABLE}"
      GRANGAS_PYTHONPATH="${PROJECT_SOURCE_DIR}/python:${GRANGAS_PYTHON_BUILD_DIR}")
  add_dependencies(bench_run _grangas)
endif()
