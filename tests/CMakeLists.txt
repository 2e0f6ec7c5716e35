include(GoogleTest)
# grangas_add_test(NAME SOURCES s1 s2 LIBS l1 l2 [LABELS long] [ENVIRONMENT VAR=value ...])
# Each test gets the label ci (or LABELS) and the name of its folder (engine, io, run, ...), which
# selects the sanitized subset of CI (scripts/asan.sh). The target tests_<folder> builds the
# folder's executables that are not `long`, exactly what `ctest -L <folder> -LE long` runs, so a
# subset is built and run from one list (a test added to a folder cannot be left unbuilt).
function(grangas_add_test NAME)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS;ENVIRONMENT" ${ARGN})
  add_executable(${NAME} ${T_SOURCES})
  target_link_libraries(${NAME} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_include_directories(${NAME} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  if(NOT T_LABELS)
    set(T_LABELS ci)
  endif()
  get_filename_component(part ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  if(NOT "long" IN_LIST T_LABELS)
    if(NOT TARGET tests_${part})
      add_custom_target(tests_${part})
    endif()
    add_dependencies(tests_${part} ${NAME})
  endif()
  gtest_discover_tests(${NAME} DISCOVERY_TIMEOUT 60)
  # gtest_discover_tests (CMake 3.25) cannot pass list-valued properties: a file that ctest reads
  # after the discovered tests sets them on each (their names are in ${NAME}_TESTS).
  set(props "LABELS \"${T_LABELS};${part}\"")
  if(T_ENVIRONMENT)
    string(APPEND props " ENVIRONMENT \"${T_ENVIRONMENT}\"")
  endif()
  set(f ${CMAKE_CURRENT_BINARY_DIR}/${NAME}_properties.cmake)
  file(WRITE ${f} "if(DEFINED ${NAME}_TESTS)\n"
                  "  set_tests_properties(\${${NAME}_TESTS} PROPERTIES ${props})\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${f})
endfunction()

# A full disk without root for the full-disk tests (tests/util/full_disk_shim.cpp, LD_PRELOAD):
# never sanitized, since it is preloaded into programs that may not be.
add_library(grangas_full_disk MODULE util/full_disk_shim.cpp)
target_link_libraries(grangas_full_disk PRIVATE ${CMAKE_DL_LIBS})
target_compile_options(grangas_full_disk PRIVATE -fno-sanitize=all)
target_link_options(grangas_full_disk PRIVATE -fno-sanitize=all)

foreach(part core theory engine measure io run cli dsmc figures sweep checkpoint h5md install python validation
             docs scripts)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
