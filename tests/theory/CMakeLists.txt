# test_theory: the theory formulas against hand values, against each other (round trips) and
# against an independent quadrature of the collision integrals (collision_moments.hpp).
grangas_add_test(test_theory
  SOURCES test_enskog.cpp test_sonine.cpp test_sonine_theory.cpp test_collision_moments.cpp
          test_report.cpp test_sonine_a3.cpp test_hcs.cpp test_mixture.cpp
  LIBS grangas_theory
)
