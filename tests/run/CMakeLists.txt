grangas_add_test(test_run SOURCES test_run.cpp LIBS grangas_run)
# The one validation of a run: limits, contradictions, memory (run/plan_checks.hpp).
grangas_add_test(test_plan_checks SOURCES test_plan_checks.cpp LIBS grangas_run)
# Free cooling and starting from saved states (cheap: a few seconds).
grangas_add_test(test_cooling SOURCES test_cooling.cpp LIBS grangas_run grangas_dsmc)
grangas_add_test(test_cooling_analysis SOURCES test_cooling_analysis.cpp LIBS grangas_run)
grangas_add_test(test_extend SOURCES test_extend.cpp LIBS grangas_run)
grangas_add_test(test_sampling_phase SOURCES test_sampling_phase.cpp LIBS grangas_run)
grangas_add_test(test_collapse_model SOURCES test_collapse_model.cpp LIBS grangas_run)
# Free cooling: checkpoints and resume bit for bit, replicas and their ensemble (seconds).
grangas_add_test(test_cooling_resume SOURCES test_cooling_resume.cpp LIBS grangas_run)
# Free cooling on the one run driver: replicas on threads, progress, summary.json, snapshots.
grangas_add_test(test_cooling_driver SOURCES test_cooling_driver.cpp LIBS grangas_run)
# Free cooling above L_c: the shear instability and its report (seconds).
grangas_add_test(test_cooling_instability SOURCES test_cooling_instability.cpp LIBS grangas_run)
# The long HCS validations (minutes; docs/cooling.md): ctest -L long -R CoolingLong
grangas_add_test(test_cooling_long SOURCES test_cooling_long.cpp LIBS grangas_run grangas_dsmc
                 LABELS long)
# The re-sort schedule in collisions, not time, as the temperature falls (counts: a second).
grangas_add_test(test_reorder_schedule SOURCES test_reorder_schedule.cpp LIBS grangas_run)
