grangas_add_test(test_measure_distribution
  SOURCES test_sonine.cpp test_speed_distribution.cpp test_tail_fit.cpp test_fits.cpp
          test_blocking.cpp
  LIBS grangas_measure grangas_theory)
grangas_add_test(test_measure_correlation
  SOURCES test_correlation.cpp test_fft_vs_pairs.cpp test_fft_precision.cpp
  LIBS grangas_measure)
grangas_add_test(test_measure_sampler
  SOURCES test_sampler.cpp test_results_h5.cpp
  LIBS grangas_measure grangas_io ${HDF5_C_HL_LIBRARIES} ${HDF5_C_LIBRARIES})
target_include_directories(test_measure_sampler PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
