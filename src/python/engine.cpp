// python/engine.cpp — grangas.Engine: the event-driven engine on numpy arrays, with the
// EngineParams that the run driver builds from a config (run/plan: engine_params(make_plan)),
// so kicks, restitution and collapse guard are those of `grangas run`; and the initial state
// and the plan of a config (the time unit tau, F, the kick interval).
#include "engine/engine.hpp"

#include <pybind11/stl.h>

#include <cmath>
#include <numeric>
#include <string>

#include "core/errors.hpp"
#include "engine/initial_state.hpp"
#include "io/config.hpp"
#include "io/particle_check.hpp"
#include "python/bindings.hpp"
#include "python/interrupt.hpp"
#include "run/plan.hpp"
#include "run/plan_checks.hpp"

namespace grangas::python {

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::string fmt_count(size_t np, size_t nv, int64_t n) {
  return "positions (" + std::to_string(np) + " rows) and velocities (" + std::to_string(nv) +
         " rows) must both have system.n_particles = " + std::to_string(n) + " rows";
}

Engine make_engine(const std::string& toml_text, const Array& pos, const Array& vel,
                   double start_time, uint64_t kick_step) {
  const Config c = parse_config(toml_text);
  std::vector<Vec3> p = to_vec3(pos, "positions"), v = to_vec3(vel, "velocities");
  if (p.size() != v.size() || int64_t(p.size()) != c.system.n_particles)
    throw InputError(fmt_count(p.size(), v.size(), c.system.n_particles));
  if (!(std::isfinite(start_time) && start_time >= 0))
    throw InputError("Engine: start_time = " + std::to_string(start_time) +
                     " must be a finite time >= 0");
  const RunPlan plan = make_plan(c);
  // The checks of system.initial (io/particle_check.hpp): positions wrapped into the box.
  if (const auto problem = particle_problem(p, v, plan.box_length, {.wrap = true}))
    throw InputError("Engine: " + *problem);
  return Engine(engine_params(plan, c), p, v, start_time, kick_step);
}

// The engine of save_state()'s bytes, parameters from the config (F and the near-pair list
// parameters come from the state); bytes that are no engine state are bad input.
Engine engine_from_state(const std::string& toml_text, const py::bytes& state) {
  const Config c = parse_config(toml_text);
  const std::string bytes = state;
  try {
    return Engine(engine_params(make_plan(c), c), bytes);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("Engine: the saved state does not decode (") + e.what() + ")");
  }
}

}  // namespace

py::dict stats_dict(const EngineStats& s) {
  return make_dict({{"collisions", py::cast(s.collisions)},
                    {"guarded_collisions", py::cast(s.guarded_collisions)},
                    {"cell_crossings", py::cast(s.cell_crossings)},
                    {"stale_events", py::cast(s.stale_events)},
                    {"kicks", py::cast(s.kicks)},
                    {"kick_events", py::cast(s.kick_events)},
                    {"rebuilds", py::cast(s.rebuilds)},
                    {"injected_energy", py::cast(s.injected_energy)},
                    {"dissipated_energy", py::cast(s.dissipated_energy)},
                    {"virial", py::cast(s.virial)},
                    {"ke_integral", py::cast(s.ke_integral)}});
}

namespace {

// positions, velocities in id order, ids, time
py::tuple snapshot_tuple(const Engine& e) {
  const Snapshot s = e.snapshot();
  std::vector<Vec3> pos(s.pos.size()), vel(s.vel.size());
  for (size_t k = 0; k < s.id.size(); ++k) {
    pos[s.id[k]] = s.pos[k];
    vel[s.id[k]] = s.vel[k];
  }
  py::array_t<uint32_t> ids(py::ssize_t(s.id.size()));
  std::iota(ids.mutable_data(), ids.mutable_data() + s.id.size(), 0u);
  return py::make_tuple(from_vec3(pos), from_vec3(vel), ids, s.time);
}

py::dict plan_dict(const RunPlan& p) {
  return make_dict({{"n_particles", py::cast(p.n)},
                    {"box_length", py::cast(p.box_length)},
                    {"volume_fraction", py::cast(p.volume_fraction)},
                    {"restitution", py::cast(p.restitution)},
                    {"temperature", py::cast(p.temperature)},
                    {"strength", py::cast(p.strength)},
                    {"forced", py::cast(p.forced)},
                    {"refine", py::cast(p.refine)},
                    {"a2_hs", py::cast(p.a2_hs)},
                    {"collision_time", py::cast(p.collision_time)},
                    {"mean_kick_interval", py::cast(p.mean_kick_interval)},
                    {"kick_interval", py::cast(p.kick_interval)},
                    {"kicked", py::cast(p.kicked)},
                    {"equilibration_time", py::cast(p.equilibration_time)},
                    {"data_set_interval", py::cast(p.data_set_interval)},
                    {"note", py::cast(p.note)}});
}

}  // namespace

void bind_engine(py::module_& m) {
  py::class_<EngineStats>(m, "EngineStats", "cumulative counters of an Engine at one moment")
      .def("to_dict", &stats_dict);
  py::class_<Engine>(m, "Engine")
      .def(py::init(&make_engine), py::arg("toml_text"), py::arg("positions"),
           py::arg("velocities"), py::arg("start_time") = 0.0, py::arg("kick_step") = 0)
      .def(
          "advance_to",
          [](Engine& e, double t) {
            // NaN or infinity never comes due: the call would run for ever (grangas.Engine
            // checks the clock limit too, with the plan's tau: check_advance_to).
            if (!std::isfinite(t))
              throw InputError("Engine.advance_to(t = " + std::to_string(t) +
                               "): t must be a finite time >= the engine's time");
            // GIL released; Ctrl-C stops it within ~10 ms (python/interrupt.hpp), leaving the
            // engine interrupted: the next call must ask for the same t.
            advance_interruptible(e, t);
          },
          py::arg("t"), "process every event before t, then bring all particles to time t")
      .def(py::init(&engine_from_state), py::arg("toml_text"), py::arg("state"),
           "the engine that save_state() wrote, with the parameters of this config")
      .def(
          "save_state", [](const Engine& e) { return py::bytes(e.save_state()); },
          "the whole state (engine/engine_state.cpp), synchronised or not")
      .def(
          "counters", [](const Engine& e) { return e.stats(); },
          "the cumulative counters (EngineStats), to take differences from")
      .def("restore_counters", &Engine::restore_stats, py::arg("counters"),
           "put back the counters of an engine this one replaces (a new state, same run)")
      .def_property_readonly("time", &Engine::time)
      .def_property_readonly("size", &Engine::size)
      .def_property_readonly("box_length", &Engine::box_length)
      .def_property_readonly("kick_step", &Engine::kick_step)
      .def_property("noise_strength", &Engine::noise_strength,
                    [](Engine& e, double f) {
                      if (!(std::isfinite(f) && f >= 0))
                        throw InputError("noise_strength = " + std::to_string(f) +
                                         ": must be a finite number >= 0 (F of Eq. 3)");
                      e.set_noise_strength(f);
                    })
      .def_property_readonly("stats", [](const Engine& e) { return stats_dict(e.stats()); })
      .def("kinetic_energy", &Engine::kinetic_energy)
      .def("momentum",
           [](const Engine& e) {
             const Vec3 p = e.momentum();
             return from_vector({p.x, p.y, p.z});
           })
      .def("snapshot", &snapshot_tuple, "(positions, velocities, ids, time), in id order")
      .def("min_pair_distance", &Engine::min_pair_distance_all_pairs);
  m.def(
      "lattice_positions", [](uint32_t n, double l) { return from_vec3(lattice_positions(n, l)); },
      py::arg("n"), py::arg("box_length"));
  m.def(
      "maxwellian_velocities",
      [](uint32_t n, double t, uint64_t seed) {
        return from_vec3(maxwellian_velocities(n, t, seed));
      },
      py::arg("n"), py::arg("temperature"), py::arg("seed"));
  m.def("check_advance_to", &check_advance_target, py::arg("now"), py::arg("t"),
        py::arg("collision_time"), py::arg("n_particles"),
        "InputError unless t is finite, >= now and within the clock limit of N particles");
  m.def(
      "plan",
      [](const std::string& toml_text) { return plan_dict(make_plan(parse_config(toml_text))); },
      py::arg("toml_text"), "run/plan's numbers for a config: tau, F, kick interval, ...");
}

}  // namespace grangas::python
