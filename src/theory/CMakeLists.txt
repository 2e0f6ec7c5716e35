# grangas_theory: kinetic-theory predictions (Enskog state, Sonine coefficients) that the
# measurements are compared with; see docs/theory.md.
add_library(grangas_theory
  enskog.cpp
  sonine_theory.cpp
  report.cpp
  sonine_a3.cpp
  hcs.cpp
  mixture.cpp
  mixture_report.cpp
)
target_link_libraries(grangas_theory
  PUBLIC grangas_core nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt
)
