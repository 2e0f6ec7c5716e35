# cmake/GrangasSanitize.cmake — GRANGAS_SANITIZE=ON builds everything (libraries, executables, the
# MPI plugin, the Python module, the tests) with AddressSanitizer + UndefinedBehaviorSanitizer.
# The CMake preset `asan` (CMakePresets.json, binary dir build-asan) turns it on (DEVELOPERS.md).
# -fno-sanitize-recover: undefined behaviour aborts the test instead of printing and passing.
option(GRANGAS_SANITIZE "Build with -fsanitize=address,undefined (the asan preset)" OFF)
if(GRANGAS_SANITIZE)
  set(GRANGAS_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined
                             -fno-omit-frame-pointer)
  # -O1 -g1: line numbers in the reports, and half the compile time of -O2 (the sanitized build
  # checks memory and UB, not speed; -ffp-contract=off keeps the numbers those of -O2).
  add_compile_options(${GRANGAS_SANITIZE_FLAGS} -O1 -g1)
  add_link_options(${GRANGAS_SANITIZE_FLAGS})
  # The Python interpreter is not sanitized: it must preload the ASan runtime before it imports
  # the sanitized grangas._grangas; CPython's own allocations are not ours, so no leak check.
  # libstdc++ is preloaded with it: python3 does not link it, and ASan's __cxa_throw interceptor
  # finds no real __cxa_throw otherwise ("CHECK failed: asan_interceptors.cpp:320" at the first
  # C++ exception, e.g. a bad config in python.test_run).
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE _asan_lib OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
                  OUTPUT_VARIABLE _stdcxx_lib OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(GRANGAS_SANITIZE_PYTHON_ENV "LD_PRELOAD=${_asan_lib}:${_stdcxx_lib}" "ASAN_OPTIONS=detect_leaks=0"
      CACHE INTERNAL "environment of the Python interpreter in the tests")
  # Ranks started by mpirun inherit this: Open MPI's components stay loaded (so LSan can name
  # them), full stacks, and the suppressions of Open MPI's own allocations (lsan-openmpi.supp).
  set(GRANGAS_SANITIZE_MPI_ENV "OMPI_MCA_mca_base_component_disable_dlclose=1"
      "PMIX_MCA_mca_base_component_disable_dlclose=1" "ASAN_OPTIONS=fast_unwind_on_malloc=0"
      "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_LIST_DIR}/lsan-openmpi.supp"
      CACHE INTERNAL "environment of the tests that run mpirun")
else()
  set(GRANGAS_SANITIZE_PYTHON_ENV "" CACHE INTERNAL "")
  set(GRANGAS_SANITIZE_MPI_ENV "" CACHE INTERNAL "")
endif()
