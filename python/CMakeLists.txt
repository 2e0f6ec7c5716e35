# python/CMakeLists.txt — the Python package `grangas`: the compiled core grangas._grangas
# (pybind11, sources in src/python) and the pure-Python layer python/grangas (docs/python.md).
#
# In the build tree the module lands in <build>/python/grangas/ and the package's
# pkgutil.extend_path joins it to the sources in python/grangas, so PYTHONPATH=<src>/python:
# <build>/python works without copying; `cmake --install` puts both into
# GRANGAS_PYTHON_INSTALL_DIR (cmake/GrangasPython.cmake).
find_package(pybind11 CONFIG REQUIRED)

set(GRANGAS_PYTHON_BUILD_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "")
pybind11_add_module(_grangas
  ${PROJECT_SOURCE_DIR}/src/python/module.cpp
  ${PROJECT_SOURCE_DIR}/src/python/config.cpp
  ${PROJECT_SOURCE_DIR}/src/python/run.cpp
  ${PROJECT_SOURCE_DIR}/src/python/engine.cpp
  ${PROJECT_SOURCE_DIR}/src/python/theory.cpp
  ${PROJECT_SOURCE_DIR}/src/python/measure.cpp
  ${PROJECT_SOURCE_DIR}/src/python/sweep.cpp
  ${PROJECT_SOURCE_DIR}/src/python/interrupt.cpp
  ${PROJECT_SOURCE_DIR}/src/python/simulation.cpp
  ${PROJECT_SOURCE_DIR}/src/python/simulation_io.cpp)
target_include_directories(_grangas PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(_grangas PRIVATE grangas_sweep grangas_run grangas_io grangas_measure grangas_theory
                                       grangas_engine fmt::fmt)
set_target_properties(_grangas PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${GRANGAS_PYTHON_BUILD_DIR}/grangas)

install(TARGETS _grangas LIBRARY DESTINATION ${GRANGAS_PYTHON_INSTALL_DIR}/grangas)
install(DIRECTORY grangas DESTINATION ${GRANGAS_PYTHON_INSTALL_DIR}
        FILES_MATCHING PATTERN "*.py" PATTERN "py.typed" PATTERN "__pycache__" EXCLUDE)
