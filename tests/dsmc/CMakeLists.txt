# Tests of grangas_dsmc: the parts one by one, the steady a2 against the Sonine theory (ci size),
# and, labelled long, the precise comparisons (two-term vs one-term, dt and N convergence, MD).
grangas_add_test(test_dsmc
  SOURCES test_dsmc_unit.cpp test_dsmc_validation.cpp test_dsmc_groups.cpp test_dsmc_mixture.cpp
  LIBS grangas_dsmc grangas_engine)
grangas_add_test(test_dsmc_long
  SOURCES test_dsmc_long.cpp test_dsmc_md.cpp test_dsmc_mixture_long.cpp test_dsmc_mixture_md.cpp
  LIBS grangas_dsmc grangas_run grangas_engine
  LABELS long)
