add_library(grangas_engine engine.cpp engine_state.cpp predict.cpp rebuild.cpp near_lists.cpp kicks.cpp cell_grid.cpp
  initial_state.cpp)
target_link_libraries(grangas_engine PUBLIC grangas_core grangas_forcing fmt::fmt)
find_package(Threads REQUIRED)
target_link_libraries(grangas_engine PUBLIC Threads::Threads)
