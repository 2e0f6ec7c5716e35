// python/theory.cpp — src/theory for Python (grangas.theory): the closed forms of the paper with
// its equation numbers, vectorised over numpy arrays, and the report of `grangas theory`.
#include <pybind11/stl.h>

#include <optional>

#include "core/errors.hpp"
#include "python/bindings.hpp"
#include "theory/enskog.hpp"
#include "theory/mixture_report.hpp"
#include "theory/report.hpp"
#include "theory/sonine_a3.hpp"
#include "theory/sonine_polynomials.hpp"
#include "theory/sonine_theory.hpp"

namespace grangas::python {

namespace {

py::dict two_term(const theory::SonineTwoTerm& s) {
  return make_dict(
      {{"a2", py::cast(s.a2)}, {"a3", py::cast(s.a3)}, {"converged", py::cast(s.converged)}});
}

}  // namespace

void bind_theory(py::module_& m) {
  namespace th = theory;
  py::module_ t = m.def_submodule("theory", "src/theory (docs/theory.md)");
  t.def("chi", py::vectorize(&th::chi), py::arg("nu"), "Carnahan-Starling contact value");
  t.def("number_density", py::vectorize(&th::number_density), py::arg("nu"));
  t.def("collision_frequency", py::vectorize(&th::collision_frequency), py::arg("nu"),
        py::arg("temperature"), py::arg("a2") = 0.0, "Enskog 4 n chi sqrt(pi T) (1 - a2/16)");
  t.def("mean_collision_time", py::vectorize(&th::mean_collision_time), py::arg("nu"),
        py::arg("temperature"), py::arg("a2") = 0.0);
  t.def("compressibility_factor", py::vectorize(&th::compressibility_factor), py::arg("e"),
        py::arg("nu"), "Z = p / (n T) = 1 + 2 (1 + e) nu chi");
  t.def("cooling_rate", py::vectorize(&th::cooling_rate), py::arg("e"), py::arg("nu"),
        py::arg("temperature"), py::arg("a2") = 0.0);
  t.def("noise_strength", py::vectorize(&th::noise_strength), py::arg("e"), py::arg("nu"),
        py::arg("temperature"), py::arg("a2") = 0.0, "steady Eq. 3 F: 2F = zeta(T) T");
  t.def("temperature_from_strength", py::vectorize(&th::temperature_from_strength), py::arg("e"),
        py::arg("nu"), py::arg("strength"), py::arg("a2") = 0.0);
  t.def("kick_variance", py::vectorize(&th::kick_variance), py::arg("strength"),
        py::arg("interval"));
  t.def("a2_hs", py::vectorize(&th::a2_hs), py::arg("dimension"), py::arg("e"),
        "Eq. 12 with van Noije & Ernst's (1 - e) (docs/theory.md)");
  t.def("a2_hs_as_printed", py::vectorize(&th::a2_hs_as_printed), py::arg("dimension"),
        py::arg("e"), "Eq. 12 as printed, (1 - e^2): only to show the misprint");
  t.def("a2_mm", py::vectorize(&th::a2_mm), py::arg("e"), "Eq. 16: (1 - e^2)^2 / 4");
  t.def("dissipation_parameter", py::vectorize(&th::dissipation_parameter), py::arg("e"));
  t.def("sonine", py::vectorize([](int k, double x) { return th::sonine(k, x); }), py::arg("k"),
        py::arg("x"), "S_k(x) of Eq. 8, x = c^2");
  t.def("sonine_norm", &th::sonine_norm, py::arg("k"), "right-hand side of Eq. 9");
  t.def(
      "sonine_mb_norm", [](int k) { return th::sonine_mb_norm(k).value(); }, py::arg("k"),
      "<S_k(c^2)^2> under f_MB (the prefactor of Eq. 20)");
  t.def(
      "sonine_coefficients",
      [](int k) {
        std::vector<double> c;
        for (const th::Rational& r : th::sonine_coefficients(k)) c.push_back(r.value());
        return c;
      },
      py::arg("k"), "c_0..c_k of S_k(x) = sum_p c_p x^p");
  t.def(
      "two_term_linear", [](double e) { return two_term(th::two_term_linear(e)); }, py::arg("e"),
      "(a2, a3) of hard spheres, both balances linearised");
  t.def(
      "two_term_nonlinear", [](double e) { return two_term(th::two_term_nonlinear(e)); },
      py::arg("e"), "(a2, a3) of hard spheres with every term of the truncated f");
  t.def(
      "maxwell_exact", [](double e) { return two_term(th::maxwell_exact(e)); }, py::arg("e"),
      "(a2, a3) of pseudo-Maxwell molecules, exact for that model");
  t.def(
      "report_json",
      [](double e, double nu, std::optional<double> temperature, std::optional<double> strength) {
        return th::theory_json(e, nu, temperature, strength).dump();
      },
      py::arg("restitution"), py::arg("volume_fraction"), py::arg("temperature") = py::none(),
      py::arg("strength") = py::none(), "`grangas theory --json` as JSON text");
  t.def(
      "report_text",
      [](double e, double nu, std::optional<double> temperature, std::optional<double> strength) {
        return th::theory_text(e, nu, temperature, strength);
      },
      py::arg("restitution"), py::arg("volume_fraction"), py::arg("temperature") = py::none(),
      py::arg("strength") = py::none(), "`grangas theory` as text");
  t.def(
      "mixture_json",
      [](const std::vector<std::vector<double>>& species, const std::vector<double>& restitution,
         double nu, std::optional<double> temperature, std::optional<double> strength) {
        th::MixtureState m;
        for (const auto& s : species) {
          if (s.size() != 3) throw InputError("theory: a species is (diameter, mass, fraction)");
          m.species.push_back({s[0], s[1], s[2]});
        }
        m.restitution = restitution;
        m.volume_fraction = nu;
        return th::mixture_json(m, temperature, strength).dump();
      },
      py::arg("species"), py::arg("restitution"), py::arg("volume_fraction"),
      py::arg("temperature") = py::none(), py::arg("strength") = py::none(),
      "`grangas theory --species ... --json` as JSON text (theory/mixture_report.hpp)");
  t.attr("A2_CROSSOVER") = th::kA2Crossover;
  t.attr("CLOSE_PACKING") = th::kClosePacking;
}

}  // namespace grangas::python
