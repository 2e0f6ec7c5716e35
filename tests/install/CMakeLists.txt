# The install test: `cmake --install` into a temporary prefix, then the installed `grangas run`
# and `grangas figures`, `import grangas` with the interpreter CMake found, and a consumer of the
# CMake package, all from outside the source tree (test_install.sh; others extend it).
set(_install_test_py "")
if(GRANGAS_BUILD_PYTHON)
  set(_install_test_py ${Python3_EXECUTABLE} ${GRANGAS_PYTHON_INSTALL_DIR})
endif()
add_test(NAME install.prefix
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${PROJECT_BINARY_DIR}
                 ${_install_test_py})
# In a sanitized tree (the asan preset) the installed Python module needs the ASan runtime preloaded
# into Debian's python3 (cmake/GrangasSanitize.cmake): GRANGAS_PYTHON_ENV, words for `env`.
list(JOIN GRANGAS_SANITIZE_PYTHON_ENV " " _install_test_py_env)
set_tests_properties(install.prefix PROPERTIES LABELS ci TIMEOUT 300
                     ENVIRONMENT "GRANGAS_PYTHON_ENV=${_install_test_py_env}")
