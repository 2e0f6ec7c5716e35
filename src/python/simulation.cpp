// python/simulation.cpp — the pieces of the run driver that grangas.Simulation drives one at a
// time: the engine of replica 0 built as run_replica builds it (replica seed, engine_params,
// start_state: lattice or system.initial), the equilibration stages (run/equilibrate.hpp), the
// data-set times (data_set_time), one interval's thermodynamics (run/thermo.hpp), the samplers
// of src/measure on the engine's snapshot, and `grangas sweep` (sweep/sweep.hpp). Being the
// same functions, a Simulation that calls them at the driver's times gets the CLI's numbers.
#include <pybind11/stl.h>

#include <string>

#include "core/errors.hpp"
#include "engine/engine.hpp"
#include "io/config.hpp"
#include "io/results_h5.hpp"
#include "measure/sampler.hpp"
#include "python/bindings.hpp"
#include "python/interrupt.hpp"
#include "run/equilibrate.hpp"
#include "run/mixture.hpp"
#include "run/plan.hpp"
#include "run/replica.hpp"
#include "run/run.hpp"
#include "run/thermo.hpp"
#include "sweep/sweep.hpp"

namespace grangas::python {

namespace {

// run_replica's engine for replica 0 of the config (its seed: replica_seed), fresh.
Engine run_engine(const std::string& toml_text) {
  const Config c = parse_config(toml_text);
  const RunPlan plan = make_plan(c);
  const uint64_t seed = replica_seed(c.run.seed, 0, uint32_t(c.run.replicas));
  return fresh_replica_engine(replica_engine_params(plan, c, seed, unsigned(c.engine.threads)), c,
                              plan, seed);
}

py::dict thermo_dict(const Thermo& t) {
  return make_dict({{"time", py::cast(t.time)},
                    {"temperature", py::cast(t.temperature)},
                    {"mean_temperature", py::cast(t.mean_temperature)},
                    {"collision_frequency", py::cast(t.collision_frequency)},
                    {"collision_frequency_fast", py::cast(t.collision_frequency_fast)},
                    {"pressure", py::cast(t.pressure)},
                    {"injected_rate", py::cast(t.injected_rate)},
                    {"dissipated_rate", py::cast(t.dissipated_rate)},
                    {"momentum", py::cast(t.momentum)},
                    {"guarded_fraction", py::cast(t.guarded_fraction)},
                    {"tc_fraction", py::cast(t.tc_fraction)}});
}

// The equilibration protocol of one replica, a stage per call (run/equilibrate.hpp).
struct Equilibration {
  RunPlan plan;
  EquilibrationState state;
  std::vector<std::string> log;
};

py::dict equilibration_result(const EquilibrationResult& r) {
  return make_dict({{"strength", py::cast(r.strength)},
                    {"temperature", py::cast(r.temperature)},
                    {"drift", py::cast(r.drift)},
                    {"drift_allowed", py::cast(r.drift_allowed)},
                    {"steady", py::cast(r.steady)},
                    {"stages", py::cast(r.stages)}});
}

bool equilibration_stage(Equilibration& q, Engine& e) {
  SignalCheck signals;
  bool done = false;
  {
    py::gil_scoped_release nogil;
    done = equilibrate_stage(
        e, q.plan, q.state, [&q](const std::string& line) { q.log.push_back(line); },
        signals.predicate());
  }
  if (!done && signals.raised()) throw py::error_already_set();
  return done;
}

}  // namespace

// The checkpoint of a Simulation (simulation_io.cpp).
void bind_simulation_io(py::module_& m);

void bind_simulation(py::module_& m) {
  bind_simulation_io(m);  // first: it registers EquilibrationState
  m.def("run_engine", &run_engine, py::arg("toml_text"),
        "the engine of replica 0 of a run of this config at t = 0, as run_replica builds it");
  m.def(
      "replica_seed",
      [](uint64_t seed, uint32_t replica, uint32_t replicas) {
        return replica_seed(seed, replica, replicas);
      },
      py::arg("seed"), py::arg("replica"), py::arg("replicas"));
  m.def(
      "data_set_time",
      [](const std::string& toml_text, uint64_t seed, double t_start, uint64_t k) {
        return data_set_time(make_plan(parse_config(toml_text)), seed, t_start, k);
      },
      py::arg("toml_text"), py::arg("seed"), py::arg("t_start"), py::arg("k"),
      "the time of data set k of a replica whose measurement starts at t_start");
  m.def(
      "thermo_since",
      [](const EngineStats& a, double t0, const Engine& e) {
        const Snapshot snap = e.snapshot();  // engine order: the CLI's sums, bit for bit
        return thermo_dict(
            thermo_between(a, e.stats(), e.time() - t0, e.size(), snap, e.momentum()));
      },
      py::arg("counters"), py::arg("t0"), py::arg("engine"),
      "run/thermo.hpp's numbers of the interval from (counters, t0) to the engine's now");
  py::class_<Equilibration>(m, "Equilibration")
      .def(py::init([](const std::string& toml_text) {
             const Config c = parse_config(toml_text);
             Equilibration q{make_plan(c), {}, {}};
             q.state = start_equilibration(q.plan, c.run.drift_tolerance);
             return q;
           }),
           py::arg("toml_text"))
      .def(py::init([](const std::string& toml_text, const EquilibrationState& st) {
             return Equilibration{make_plan(parse_config(toml_text)), st, {}};
           }),
           py::arg("toml_text"), py::arg("state"))
      .def_property_readonly("state", [](const Equilibration& q) { return q.state; })
      .def("stage", &equilibration_stage, py::arg("engine"),
           "one stage (false never: Ctrl-C raises KeyboardInterrupt inside a stage)")
      .def_property_readonly("done", [](const Equilibration& q) { return q.state.done; })
      .def_property_readonly(
          "result", [](const Equilibration& q) { return equilibration_result(q.state.result); })
      .def_property_readonly("log", [](const Equilibration& q) { return q.log; });
  py::class_<measure::Sampler>(m, "Sampler")
      .def(py::init([](const std::string& toml_text, double box_length) {
             const Config c = parse_config(toml_text);
             return measure::Sampler(c.measure, box_length, species_spec(c));
           }),
           py::arg("toml_text"), py::arg("box_length"))
      .def(
          "add", [](measure::Sampler& s, const Engine& e) { s.add(e.snapshot()); },
          py::arg("engine"), py::call_guard<py::gil_scoped_release>(),
          "one data set: the engine's snapshot, in its order (the run's sums)")
      .def_property_readonly("data_sets", &measure::Sampler::data_sets)
      .def(
          "summary_json", [](const measure::Sampler& s) { return s.summary_json().dump(); },
          "the measurement part of summary.json")
      .def(
          "write_results",
          [](const measure::Sampler& s, const std::string& path, const std::string& toml_text) {
            write_results_h5(path, s.results(), toml_text);
          },
          py::arg("path"), py::arg("toml_text"), "results.h5 of these data sets (atomic)");
  m.def(
      "run_sweep",
      [](const std::string& spec, bool is_path, const std::string& out, int jobs, bool quiet) {
        const SweepSpec sweep = is_path ? load_sweep_file(spec) : parse_sweep(spec);
        check_sweep_dir(sweep, out);  // InputError before the thread starts
        SweepOptions o;
        o.out_dir = out;
        o.jobs = jobs;
        o.quiet = quiet;
        return drive([&sweep, &o](RunOptions&) { return run_sweep(sweep, o); }, RunOptions{},
                     py::none());
      },
      py::arg("spec"), py::arg("is_path"), py::arg("out"), py::arg("jobs") = 1,
      py::arg("quiet") = true,
      "run_sweep of sweep/sweep.hpp (`grangas sweep`); returns (exit code, interrupted)");
}

}  // namespace grangas::python
