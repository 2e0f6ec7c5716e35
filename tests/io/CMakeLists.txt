# Tests of grangas_io: config parsing and resolution, atomic writes, progress output.
grangas_add_test(test_io
  SOURCES test_config_parse.cpp test_config_errors.cpp test_config_docs.cpp test_atomic_file.cpp
          test_progress.cpp test_error_text.cpp test_config_species.cpp
  LIBS grangas_io)
target_compile_definitions(test_io PRIVATE GRANGAS_CONFIG_DOC="${PROJECT_SOURCE_DIR}/docs/config.md")
