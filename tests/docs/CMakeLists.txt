# The documentation as a product: every link between pages resolves, docs/index.md reaches every
# page, no page narrates the project's history (check_docs.py); and the API reference builds
# from the code with warnings as errors: Sphinx autodoc of the Python package grangas and Doxygen
# of the installed C++ headers (api_docs_test.sh, into BUILD/docs/api).
add_test(NAME docs.links
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.links PROPERTIES LABELS "ci;docs" TIMEOUT 60)
if(GRANGAS_BUILD_PYTHON)
  add_test(NAME docs.api
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/api_docs_test.sh ${Python3_EXECUTABLE}
                   ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(docs.api PROPERTIES LABELS "ci;docs" TIMEOUT 600 ENVIRONMENT
    "PYTHONPATH=${PROJECT_SOURCE_DIR}/python:${GRANGAS_PYTHON_BUILD_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()
# The comparison with other event-driven codes (bench/compare, docs/performance.md) end to end on
# a small box with stand-ins for the other codes' binaries.
if(GRANGAS_BUILD_PYTHON)
  add_test(NAME docs.compare_runner
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compare_runner_test.sh ${Python3_EXECUTABLE}
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs.compare_runner PROPERTIES LABELS "ci;docs" TIMEOUT 300 ENVIRONMENT
    "PYTHONPATH=${PROJECT_SOURCE_DIR}/python:${GRANGAS_PYTHON_BUILD_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()
