# Benchmark of the event-driven engine (owner: engine): the paper's two extreme heated systems
# (nu = 4.29 %, N = 95,495 and nu = 21.4 %, N = 477,500; e = 0.5; global kicks every 0.1 mean
# collision times) and an elastic unheated run at 21.4 %. See docs/performance.md.
if(benchmark_FOUND)
  add_executable(bench_engine ${CMAKE_CURRENT_LIST_DIR}/bench_engine.cpp)
  target_link_libraries(bench_engine PRIVATE grangas_engine grangas_theory benchmark::benchmark)
  target_include_directories(bench_engine PRIVATE ${PROJECT_SOURCE_DIR}/src)
endif()
