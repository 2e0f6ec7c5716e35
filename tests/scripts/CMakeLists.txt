# Tests of the CI scripts themselves: the skip-is-failure policy (scripts/check-skips.py) on the
# JUnit output of a real ctest run of a tiny project with passing, skipped and disabled tests.
add_test(NAME scripts.check_skips
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_check_skips.sh ${Python3_EXECUTABLE}
                 ${PROJECT_SOURCE_DIR}/scripts/check-skips.py ${CMAKE_COMMAND} ${CMAKE_CTEST_COMMAND})
set_tests_properties(scripts.check_skips PROPERTIES LABELS ci TIMEOUT 120)
