# pytest suites of the Python package grangas (docs/python.md), one ctest per file, run by the
# interpreter CMake found (cmake/GrangasPython.cmake) on the build tree's package: the sources
# in python/ and the compiled module in <build>/python. GRANGAS_EXE is the CLI they compare to.
if(NOT GRANGAS_BUILD_PYTHON)
  return()
endif()
set(PYTEST_ENV
    "PYTHONPATH=${PROJECT_SOURCE_DIR}/python:${GRANGAS_PYTHON_BUILD_DIR}"
    "GRANGAS_EXE=$<TARGET_FILE:grangas>" "PYTHONDONTWRITEBYTECODE=1" "MPLBACKEND=Agg"
    "GRANGAS_FULL_DISK_SHIM=$<TARGET_FILE:grangas_full_disk>"
    ${GRANGAS_SANITIZE_PYTHON_ENV})  # the asan preset: LD_PRELOAD of the ASan runtime
file(GLOB PYTEST_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file ${PYTEST_FILES})
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME python.${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.${name} PROPERTIES LABELS ci ENVIRONMENT "${PYTEST_ENV}"
                       TIMEOUT 600)
endforeach()
