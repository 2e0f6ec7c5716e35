grangas_add_test(test_core SOURCES test_ziggurat.cpp LIBS grangas_core)
