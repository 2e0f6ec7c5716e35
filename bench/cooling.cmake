# Benchmark of free cooling (owner: engine): cost per collision over ten decades of T, with the
# engine parameters of the run driver (N = 4000, nu = 1 %, e = 0.5). See docs/performance.md.
if(benchmark_FOUND)
  add_executable(bench_cooling ${CMAKE_CURRENT_LIST_DIR}/bench_cooling.cpp)
  target_link_libraries(bench_cooling PRIVATE grangas_run benchmark::benchmark)
  target_include_directories(bench_cooling PRIVATE ${PROJECT_SOURCE_DIR}/src)
endif()
