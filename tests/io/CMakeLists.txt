# Tests of grangas_io: config parsing and resolution, atomic writes, progress output.
grangas_add_test(test_io
  SOURCES config_parse_test.cpp config_errors_test.cpp config_docs_test.cpp atomic_file_test.cpp
          progress_test.cpp error_text_test.cpp
  LIBS grangas_io)
target_compile_definitions(test_io PRIVATE GRANGAS_CONFIG_DOC="${PROJECT_SOURCE_DIR}/docs/config.md")
