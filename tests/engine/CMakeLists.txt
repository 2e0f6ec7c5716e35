grangas_add_test(test_engine
  SOURCES reference_engine.cpp test_reference.cpp test_physics.cpp test_engine_state.cpp
          test_initial_state.cpp
          test_threads.cpp test_collapse.cpp test_event_tree.cpp test_mixture.cpp
  LIBS grangas_engine grangas_theory grangas_measure)
