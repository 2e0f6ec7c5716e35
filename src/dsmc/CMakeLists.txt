# grangas_dsmc: Direct Simulation Monte Carlo of the homogeneous Enskog-Boltzmann equation with
# white-noise heating (paper Eq. 5-7), measured by the MD's samplers; see docs/dsmc.md.
find_package(Threads REQUIRED)
add_library(grangas_dsmc collide.cpp noise.cpp solver.cpp mixture.cpp plan.cpp simulate.cpp summary.cpp
                         run_dsmc.cpp)
target_link_libraries(grangas_dsmc
  PUBLIC grangas_core grangas_io grangas_measure grangas_theory nlohmann_json::nlohmann_json
  PRIVATE grangas_engine fmt::fmt Threads::Threads)
target_include_directories(grangas_dsmc PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
