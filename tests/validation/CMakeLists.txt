# pytest suites of the reproduction of the paper (validation/grangas_validation, not installed;
# docs/reproduction/README.md), one ctest per file, run like tests/python on the build tree's
# package grangas with validation/ on PYTHONPATH. They check the verdict logic on small
# fixtures and that the committed docs/reproduction tables are what their sources give.
if(NOT GRANGAS_BUILD_PYTHON)
  return()
endif()
set(VALIDATION_ENV
    "PYTHONPATH=${PROJECT_SOURCE_DIR}/validation:${PROJECT_SOURCE_DIR}/python:${GRANGAS_PYTHON_BUILD_DIR}"
    "GRANGAS_EXE=$<TARGET_FILE:grangas>" "PYTHONDONTWRITEBYTECODE=1" "MPLBACKEND=Agg"
    ${GRANGAS_SANITIZE_PYTHON_ENV})  # the asan preset: LD_PRELOAD of the ASan runtime
file(GLOB VALIDATION_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file ${VALIDATION_FILES})
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME validation.${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(validation.${name} PROPERTIES LABELS "ci;validation"
                       ENVIRONMENT "${VALIDATION_ENV}" TIMEOUT 600)
endforeach()
