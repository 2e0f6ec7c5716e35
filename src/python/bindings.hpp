// python/bindings.hpp — the parts of the compiled module grangas._grangas, one bind_* per file,
// and the numpy <-> Vec3 conversions they share. The pure-Python package python/grangas wraps
// these into the user-facing API (docs/python.md).
#pragma once
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <functional>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "core/vec3.hpp"

namespace grangas {
struct EngineStats;
struct RunOptions;
}  // namespace grangas

namespace grangas::python {

namespace py = pybind11;

void bind_config(py::module_& m);   // config.cpp: parse, resolve, TOML / JSON of a Config
void bind_run(py::module_& m);      // run.cpp: the run driver of `grangas run`, progress, Ctrl-C
void bind_engine(py::module_& m);   // engine.cpp: Engine from numpy arrays
void bind_theory(py::module_& m);   // theory.cpp: src/theory, as `grangas theory`
void bind_measure(py::module_& m);  // measure.cpp: the samplers of src/measure on numpy arrays
void bind_sweep(py::module_& m);    // sweep.cpp: sweeps of `grangas sweep`, the table's flattening
// simulation.cpp: what grangas.Simulation needs beyond the Engine (the run's engine, the
// equilibration stages, data-set times, thermo, trajectory writers, samplers, its checkpoint)
void bind_simulation(py::module_& m);

// Runs `body` (returns an exit code) on a worker thread with the GIL released and services
// progress and Ctrl-C from this thread (run.cpp). Returns (exit code, interrupted by Ctrl-C).
py::tuple drive(const std::function<int(RunOptions&)>& body, RunOptions options,
                const py::object& callback);
// The engine's counters as a dict (engine.cpp).
py::dict stats_dict(const EngineStats& s);

// An (N, 3) float64 array as Vec3s (copied); ValueError naming `what` for any other shape.
std::vector<Vec3> to_vec3(const py::array_t<double, py::array::c_style | py::array::forcecast>& a,
                          const char* what);
// Vec3s as a new (N, 3) float64 array.
py::array_t<double> from_vec3(const std::vector<Vec3>& v);
// A vector as a new 1-D float64 array.
py::array_t<double> from_vector(const std::vector<double>& v);
// A dict of (name, value) pairs: how a C++ result struct reaches Python, one call per struct.
using Item = std::pair<const char*, py::object>;
py::dict make_dict(std::initializer_list<Item> items);

}  // namespace grangas::python
