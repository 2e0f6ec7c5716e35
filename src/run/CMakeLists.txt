add_library(grangas_run run.cpp protocol.cpp replica_session.cpp allocator.cpp out_dir.cpp
                        plan.cpp plan_checks.cpp memory_estimate.cpp equilibrate.cpp summary.cpp
                        checkpoint.cpp checkpoint_checks.cpp checkpoint_checks_counters.cpp
                        steady_protocol.cpp replica.cpp replica_seed.cpp pool.cpp stop.cpp
                        start_state.cpp cooling_protocol.cpp cooling_report.cpp cooling_state.cpp
                        cooling_ensemble.cpp cooling_replica.cpp extend.cpp thermo_results.cpp
                        analyze.cpp mixture.cpp species_summary.cpp)
target_link_libraries(grangas_run PUBLIC grangas_core grangas_io grangas_engine grangas_measure grangas_theory fmt::fmt)
