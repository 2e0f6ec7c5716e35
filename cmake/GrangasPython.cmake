# cmake/GrangasPython.cmake — the one place that finds the Python interpreter of the figures
# (`grangas figures` / `reproduce` bake it in), the bindings and the Python tests
# (override: -DPython3_EXECUTABLE=/path/to/python3).
#
# The first python3 on PATH may be one without numpy (a pyenv shim, say): the validator skips
# interpreters that cannot import the figures' modules (numpy, h5py, matplotlib), so Debian's
# python3 is taken instead. Sets Python3_EXECUTABLE (cache) and GRANGAS_PYTHON_INSTALL_DIR
# (relative to the prefix: where Debian's python3 looks for packages of that prefix).
function(grangas_python_has_modules result candidate)
  execute_process(COMMAND "${candidate}" -c "import numpy, h5py, matplotlib"
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc EQUAL 0)
    set(${result} FALSE PARENT_SCOPE)
  endif()
endfunction()

if(NOT Python3_EXECUTABLE)
  find_program(GRANGAS_PYTHON3 NAMES python3 VALIDATOR grangas_python_has_modules
               DOC "python3 with numpy, h5py and matplotlib for the figures, bindings and tests")
  if(GRANGAS_PYTHON3)
    set(Python3_EXECUTABLE "${GRANGAS_PYTHON3}" CACHE FILEPATH "Python 3 interpreter" FORCE)
  endif()
endif()
if(GRANGAS_BUILD_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)  # the bindings
else()
  find_package(Python3 REQUIRED COMPONENTS Interpreter)  # the figures and their tests
endif()
message(STATUS "grangas: Python ${Python3_VERSION} at ${Python3_EXECUTABLE}")

# Debian's python3 reads /usr/lib/python3/dist-packages for the prefix /usr and
# <prefix>/lib/python3.X/dist-packages for others (/usr/local: on its default sys.path).
if(NOT DEFINED GRANGAS_PYTHON_INSTALL_DIR)
  if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
    set(_py_dir "lib/python3/dist-packages")
  else()
    set(_py_dir "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages")
  endif()
  set(GRANGAS_PYTHON_INSTALL_DIR "${_py_dir}" CACHE STRING
      "Where `cmake --install` puts the Python package grangas (relative to the prefix)")
endif()
