grangas_add_test(test_run SOURCES test_run.cpp LIBS grangas_run)
# Free cooling and starting from saved states (cheap: a few seconds).
grangas_add_test(test_cooling SOURCES test_cooling.cpp LIBS grangas_run grangas_dsmc)
grangas_add_test(test_extend SOURCES test_extend.cpp LIBS grangas_run)
grangas_add_test(test_sampling_phase SOURCES test_sampling_phase.cpp LIBS grangas_run)
grangas_add_test(test_collapse_model SOURCES test_collapse_model.cpp LIBS grangas_run)
