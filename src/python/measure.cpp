// python/measure.cpp — the samplers of src/measure on numpy arrays, so users measure their own
// data with the code behind summary.json and results.h5: T (Eq. 6), f(c) and g(c) (Eq. 18,
// 22), Sonine coefficients by Eq. 20 and Eq. 21, and the velocity correlation of Eq. 25.
#include <pybind11/stl.h>

#include "io/config.hpp"
#include "measure/blocking.hpp"
#include "measure/fits.hpp"
#include "measure/fourier_modes.hpp"
#include "measure/sonine.hpp"
#include "measure/speed_distribution.hpp"
#include "measure/thermal.hpp"
#include "measure/velocity_correlation.hpp"
#include "python/bindings.hpp"

namespace grangas::python {

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
namespace ms = measure;

std::vector<double> c2_of(const Array& velocities) {
  const std::vector<Vec3> v = to_vec3(velocities, "velocities");
  return ms::scaled_speeds_squared(v, ms::thermal_state(v));
}

py::dict speed_distribution(const Array& velocities, double speed_bin, double speed_max) {
  const ms::SpeedBins bins(speed_bin, speed_max);
  const ms::SpeedHistogram h = ms::histogram_speeds(c2_of(velocities), bins);
  const ms::SpeedCurves s = ms::speed_curves(h, bins);
  return make_dict({{"c", from_vector(bins.centres())},
                    {"c_edges", from_vector(bins.edges())},
                    {"f", from_vector(s.f)},
                    {"g", from_vector(s.g)},
                    {"f_tilde", from_vector(s.f_tilde)},
                    {"counts", from_vector(h.counts)},
                    {"total", py::cast(h.total)},
                    {"overflow", py::cast(h.overflow)}});
}

py::dict sonine(const Array& velocities, int order) {
  const ms::SonineEstimate e = ms::sonine_coefficients(c2_of(velocities), order);
  return make_dict({{"orthogonality", from_vector(e.orthogonality)},
                    {"recursion", from_vector(e.recursion)},
                    {"moments", from_vector(e.moments)}});
}

py::dict correlation(const Array& positions, const Array& velocities, double box_length,
                     const std::string& toml_text) {
  const MeasureConfig cfg = parse_config(toml_text).measure;
  const std::vector<Vec3> pos = to_vec3(positions, "positions");
  std::vector<Vec3> vel = to_vec3(velocities, "velocities");
  if (pos.size() != vel.size()) throw py::value_error("positions and velocities differ in length");
  const ms::ThermalState th = ms::thermal_state(vel);
  for (Vec3& v : vel) v -= th.mean_velocity;  // peculiar velocities, as the Sampler passes them
  ms::CorrelationPass pass(cfg, box_length);
  ms::CorrelationCurves c;
  {
    py::gil_scoped_release nogil;
    c = pass.compute(pos, vel, th.temperature);
  }
  return make_dict({{"r", from_vector(pass.shells().centres(pass.shells().n))},
                    {"r_exact", from_vector(pass.shells().centres(pass.exact_shells()))},
                    {"parallel", from_vector(c.parallel)},
                    {"g", from_vector(c.g)},
                    {"pre", from_vector(c.pre)},
                    {"post", from_vector(c.post)},
                    {"pre_fraction", from_vector(c.pre_fraction)}});
}

std::vector<double> vector_of(const Array& a, const char* name) {
  if (a.ndim() != 1) throw py::value_error(std::string(name) + " must be one-dimensional");
  return std::vector<double>(a.data(), a.data() + a.size());
}

py::dict power_law(const Array& r, const Array& y, const Array& sigma, double r_lo, double r_hi) {
  const ms::PowerLawFit f = ms::fit_power_law(vector_of(r, "r"), vector_of(y, "y"),
                                              vector_of(sigma, "sigma"), r_lo, r_hi);
  return make_dict({{"ok", py::cast(f.ok)},
                    {"alpha", py::cast(f.alpha)},
                    {"alpha_err", py::cast(f.alpha_err)},
                    {"amplitude", py::cast(f.amplitude)},
                    {"chi2_dof", py::cast(f.chi2_dof)},
                    {"points", py::cast(f.points)}});
}

py::dict blocking(const Array& x) {
  const ms::Blocking b = ms::blocking(vector_of(x, "x"));
  return make_dict({{"n", py::cast(b.n)},
                    {"mean", py::cast(b.mean)},
                    {"std", py::cast(b.std)},
                    {"se", py::cast(b.se)},
                    {"se_err", py::cast(b.se_err)},
                    {"se_naive", py::cast(b.se_naive)},
                    {"tau_int", py::cast(b.tau_int)},
                    {"lag1", py::cast(b.lag1)},
                    {"level", py::cast(b.level)},
                    {"correlated", py::cast(b.correlated)},
                    {"converged", py::cast(b.converged)},
                    {"se_levels", from_vector(b.se_levels)}});
}

}  // namespace

void bind_measure(py::module_& m) {
  py::module_ s = m.def_submodule("measure", "src/measure on numpy arrays (docs/measurements.md)");
  s.def(
      "thermal_state",
      [](const Array& velocities) {
        const ms::ThermalState t = ms::thermal_state(to_vec3(velocities, "velocities"));
        return py::make_tuple(
            from_vector({t.mean_velocity.x, t.mean_velocity.y, t.mean_velocity.z}), t.temperature);
      },
      py::arg("velocities"), "(<v>, T of Eq. 6)");
  s.def(
      "scaled_speeds_squared", [](const Array& v) { return from_vector(c2_of(v)); },
      py::arg("velocities"), "c^2 = |v - <v>|^2 / (2T)");
  s.def("speed_distribution", &speed_distribution, py::arg("velocities"),
        py::arg("speed_bin") = 0.1, py::arg("speed_max") = 6.0,
        "f(c) (Eq. 22), g(c) (Eq. 18), f~(c) (Fig. 9) of one data set");
  s.def("sonine", &sonine, py::arg("velocities"), py::arg("order") = 5,
        "a_1..a_K by Eq. 20 (orthogonality) and Eq. 21 (recursion), and <c^2k>");
  s.def("mb_bin_probability", py::vectorize(&ms::mb_bin_probability), py::arg("c0"), py::arg("c1"),
        "exact Maxwell-Boltzmann mass of [c0, c1) (Eq. 11)");
  s.def("velocity_correlation", &correlation, py::arg("positions"), py::arg("velocities"),
        py::arg("box_length"), py::arg("toml_text") = std::string(),
        "<v1|| v2||>(r) / T of Eq. 25 and g(r), with the [measure] settings of a config");
  s.def("fit_power_law", &power_law, py::arg("r"), py::arg("y"), py::arg("sigma"),
        py::arg("r_lo") = 2.0, py::arg("r_hi") = 20.0,
        "y = B r^-(1+alpha) on [r_lo, r_hi] weighted by 1/sigma^2: the fit behind summary.json's "
        "correlation.alpha (Fig. 10)");
  s.def(
      "mode_energies",
      [](const Array& positions, const Array& velocities, double box_length,
         const std::array<int, 3>& n) {
        const std::vector<Vec3> pos = to_vec3(positions, "positions");
        const std::vector<Vec3> vel = to_vec3(velocities, "velocities");
        if (pos.size() != vel.size() || pos.empty())
          throw py::value_error("positions and velocities must be non-empty and of one length");
        if (n[0] == 0 && n[1] == 0 && n[2] == 0) throw py::value_error("n must not be (0, 0, 0)");
        const ms::ModeEnergy e = ms::mode_energy(pos, vel, box_length, n);
        return py::make_tuple(e.longitudinal, e.transverse);
      },
      py::arg("positions"), py::arg("velocities"), py::arg("box_length"), py::arg("n"),
      "(longitudinal, transverse per component) |j_k|^2 / (N T) of the momentum mode "
      "k = 2 pi n / L, velocities relative to their mean (measure/fourier_modes.hpp)");
  s.def("blocking", &blocking, py::arg("x"),
        "mean, std and the Flyvbjerg-Petersen standard error of a mean over correlated data sets, "
        "as summary.json reports it");
}

}  // namespace grangas::python
