// python/module.cpp — PYBIND11_MODULE(_grangas): the compiled half of `import grangas`.
//
// grangas::InputError becomes grangas.InputError (a ValueError) with the CLI's text, and
// CollapseError grangas.CollapseError (a RuntimeError), so Python sees the messages of the CLI.
#include <string>

#include "core/errors.hpp"
#include "core/exit_codes.hpp"
#include "io/build_info.hpp"
#include "python/bindings.hpp"

namespace grangas::python {

std::vector<Vec3> to_vec3(const py::array_t<double, py::array::c_style | py::array::forcecast>& a,
                          const char* what) {
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw py::value_error(std::string(what) + " must be an (N, 3) array");
  std::vector<Vec3> v(size_t(a.shape(0)));
  const double* p = a.data();
  for (size_t i = 0; i < v.size(); ++i) v[i] = {p[3 * i], p[3 * i + 1], p[3 * i + 2]};
  return v;
}

py::array_t<double> from_vec3(const std::vector<Vec3>& v) {
  py::array_t<double> a({py::ssize_t(v.size()), py::ssize_t(3)});
  double* p = a.mutable_data();
  for (size_t i = 0; i < v.size(); ++i) {
    p[3 * i] = v[i].x;
    p[3 * i + 1] = v[i].y;
    p[3 * i + 2] = v[i].z;
  }
  return a;
}

py::array_t<double> from_vector(const std::vector<double>& v) {
  py::array_t<double> a(py::ssize_t(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

py::dict make_dict(std::initializer_list<Item> items) {
  py::dict d;
  for (const auto& [name, value] : items) d[name] = value;
  return d;
}

}  // namespace grangas::python

PYBIND11_MODULE(_grangas, m) {
  namespace gp = grangas::python;
  m.doc() = "compiled core of grangas (use the package `grangas`, docs/python.md)";
  m.attr("__version__") = grangas::build_info().version;
  // The source commit and compiler, as in summary.json's "provenance" (io/build_info.hpp).
  const grangas::BuildInfo& b = grangas::build_info();
  m.attr("build_info") = gp::make_dict({{"version", pybind11::str(b.version)},
                                        {"commit", pybind11::str(b.commit)},
                                        {"compiler", pybind11::str(b.compiler)},
                                        {"build_type", pybind11::str(b.build_type)}});
  // The exit codes of core/exit_codes.hpp, so the Python layer spells none of them.
  m.attr("EXIT_OK") = grangas::kExitOk;
  m.attr("EXIT_FAILURE") = grangas::kExitFailure;
  m.attr("EXIT_INPUT_ERROR") = grangas::kExitInputError;
  m.attr("EXIT_COLLAPSE") = grangas::kExitCollapse;
  m.attr("EXIT_SIGNAL_BASE") = grangas::kExitSignalBase;
  static pybind11::exception<grangas::InputError> input_error(m, "InputError", PyExc_ValueError);
  static pybind11::exception<grangas::CollapseError> collapse_error(m, "CollapseError",
                                                                    PyExc_RuntimeError);
  pybind11::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const grangas::InputError& e) {
      input_error(e.what());
    } catch (const grangas::CollapseError& e) {
      collapse_error(e.what());
    }
  });
  gp::bind_config(m);
  gp::bind_run(m);
  gp::bind_engine(m);
  gp::bind_theory(m);
  gp::bind_measure(m);
  gp::bind_sweep(m);
  gp::bind_simulation(m);
}
