grangas_add_test(test_core SOURCES test_ziggurat.cpp test_random.cpp LIBS grangas_core)
