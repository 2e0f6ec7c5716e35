# The install test: `cmake --install` into a temporary prefix, then the installed `grangas run`
# and `grangas figures` from outside the source tree (install_test.sh; others extend it).
add_test(NAME install.prefix
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(install.prefix PROPERTIES LABELS ci TIMEOUT 300)
