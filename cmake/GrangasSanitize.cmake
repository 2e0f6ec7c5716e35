# cmake/GrangasSanitize.cmake — GRANGAS_SANITIZE=ON builds everything (libraries, executables, the
# MPI plugin, the Python module, the tests) with AddressSanitizer + UndefinedBehaviorSanitizer.
# The CMake preset `asan` (CMakePresets.json, binary dir build-asan) turns it on (DEVELOPERS.md).
# -fno-sanitize-recover: undefined behaviour aborts the test instead of printing and passing.
option(GRANGAS_SANITIZE "Build with -fsanitize=address,undefined (the asan preset)" OFF)
if(GRANGAS_SANITIZE)
  set(GRANGAS_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined
                             -fno-omit-frame-pointer)
  add_compile_options(${GRANGAS_SANITIZE_FLAGS} -g1)  # -g1: line numbers in the reports
  add_link_options(${GRANGAS_SANITIZE_FLAGS})
  # The Python interpreter is not sanitized: it must preload the ASan runtime before it imports
  # the sanitized grangas._grangas; CPython's own allocations are not ours, so no leak check.
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE _asan_lib OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(GRANGAS_SANITIZE_PYTHON_ENV "LD_PRELOAD=${_asan_lib}" "ASAN_OPTIONS=detect_leaks=0"
      CACHE INTERNAL "environment of the Python interpreter in the tests")
else()
  set(GRANGAS_SANITIZE_PYTHON_ENV "" CACHE INTERNAL "")
endif()
