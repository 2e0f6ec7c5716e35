# Tests of `grangas figures`, `grangas reproduce` and the plotting package python/grangas_plots
# (docs/figures.md), run by the interpreter CMake found (cmake/GrangasPython.cmake) against the
# real executable on tiny runs made by the fixture figures.make_runs (N = 500, 4 data sets); the
# figures draw their theory curves with the package grangas (grangas.theory, the C++ theory).
# The Chromium test skips (exit code 77) only when /usr/bin/chromium is absent.
set(FIG_PY ${Python3_EXECUTABLE})
set(FIG_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
set(FIG_ENV "PYTHONPATH=${PROJECT_SOURCE_DIR}/python:${GRANGAS_PYTHON_BUILD_DIR}"
            "PYTHONDONTWRITEBYTECODE=1" "MPLBACKEND=Agg"
            ${GRANGAS_SANITIZE_PYTHON_ENV})  # asan preset: ASan runtime preloaded

function(grangas_figure_test NAME SCRIPT)
  add_test(NAME figures.${NAME}
           COMMAND ${FIG_PY} ${CMAKE_CURRENT_SOURCE_DIR}/${SCRIPT} $<TARGET_FILE:grangas> ${FIG_WORK})
  set_tests_properties(figures.${NAME} PROPERTIES LABELS ci ENVIRONMENT "${FIG_ENV}"
                       SKIP_RETURN_CODE 77 TIMEOUT 600 ${ARGN})
endfunction()

grangas_figure_test(make_runs make_runs.py FIXTURES_SETUP figure_runs)
grangas_figure_test(single_run test_single_run.py FIXTURES_REQUIRED figure_runs)
grangas_figure_test(sweep test_sweep.py FIXTURES_REQUIRED figure_runs)
grangas_figure_test(report_chromium test_report_chromium.py FIXTURES_REQUIRED figure_runs)
grangas_figure_test(reproduce_resume test_reproduce.py)
grangas_figure_test(mixture test_mixture_figure.py)
