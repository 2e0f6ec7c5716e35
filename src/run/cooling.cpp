// run/cooling.cpp — the free-cooling run loop (see cooling.hpp): start state, elastic
// equilibration from the lattice, then the inelastic engine sampled on the Haff-predicted times.
#include "run/cooling.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <iostream>

#include "core/errors.hpp"
#include "engine/engine.hpp"
#include "io/atomic_file.hpp"
#include "io/final_state.hpp"
#include "run/plan.hpp"
#include "run/start_state.hpp"
#include "run/stop.hpp"
#include "run/thermo.hpp"
#include "theory/enskog.hpp"
#include "theory/hcs.hpp"

namespace grangas {

namespace {

namespace fs = std::filesystem;

// Positions and velocities by id from a snapshot in engine order.
void by_id(const Snapshot& s, std::vector<Vec3>& pos, std::vector<Vec3>& vel) {
  pos.assign(s.pos.size(), Vec3{});
  vel.assign(s.vel.size(), Vec3{});
  for (size_t k = 0; k < s.id.size(); ++k) {
    pos[s.id[k]] = s.pos[k];
    vel[s.id[k]] = s.vel[k];
  }
}

// Engine parameters scaled to the temperature the engine starts at (the plan's are for
// forcing.temperature, which a state read from a file need not have).
EngineParams cooling_params(const RunPlan& plan, const Config& c, double t_start, double e) {
  RunPlan p = plan;
  p.temperature = t_start;
  p.collision_time = theory::mean_collision_time(plan.volume_fraction, t_start);
  EngineParams ep = engine_params(p, c);
  ep.restitution = e;
  ep.forcing.reset();
  return ep;
}

}  // namespace

int run_cooling(const Config& config, const RunOptions& options) {
  const fs::path dir = options.out_dir;
  const RunPlan plan = make_plan(config);
  StartState start = start_state(config, plan, config.run.seed);  // may refuse the file
  prepare_run_dir(config, dir);
  std::ofstream logf(dir / "run.log", std::ios::app);
  auto log = [&](const std::string& s) {
    logf << s << '\n';
    logf.flush();
    if (!options.quiet) std::cerr << s << '\n';
  };
  const double e = plan.restitution, nu = plan.volume_fraction;
  log(fmt::format("grangas run (cooling): N = {}, L = {:.6g}, nu = {:.6g}, e = {}, start: {}",
                  plan.n, plan.box_length, nu, e,
                  start.from_file ? config.system.initial : "lattice + elastic equilibration"));
  if (!start.from_file && config.run.equilibration > 0) {
    // The usual equilibrated start: elastic dynamics from the lattice (no forcing, e = 1).
    Engine el(cooling_params(plan, config, plan.temperature, 1.0), start.pos, start.vel);
    el.advance_to(plan.equilibration_time);
    by_id(el.snapshot(), start.pos, start.vel);
    log(fmt::format("elastic equilibration: {} collisions per particle",
                    2.0 * double(el.stats().collisions) / plan.n));
  }
  const double t_start = temperature_of(start.vel);
  const double a2_theory = theory::a2_hcs(3, e);
  const theory::HaffLaw haff = theory::haff_law(e, nu, t_start, a2_theory);
  log(
      fmt::format("Haff's law: T0 = {:.6g}, t0 = {:.6g}, {:.6g} per collision per particle; "
                  "L = {:.4g} vs shear-mode L_c = {:.4g}",
                  t_start, haff.t0, haff.gamma, plan.box_length,
                  theory::shear_critical_box_length(e, nu, a2_theory)));

  Engine eng(cooling_params(plan, config, t_start, e), start.pos, start.vel, 0.0);
  const std::vector<double> cs =
      cooling_schedule(config.run.cooling_collisions, config.run.cooling_samples);
  std::vector<CoolingPoint> pts;
  std::string failure;
  int exit_code = 0;
  EngineStats last = eng.stats();
  try {
    for (size_t k = 0; k < cs.size(); ++k) {
      // Haff's law in collisions per particle, c = (2 / gamma) ln(1 + t / t0), inverted.
      const double t = haff.t0 * std::expm1(0.5 * haff.gamma * cs[k]);
      if (k > 0) eng.advance_to(t);
      const EngineStats now = eng.stats();
      CoolingPoint p;
      p.time = eng.time();
      p.collisions = 2.0 * double(now.collisions) / plan.n;
      const double dt = pts.empty() ? 0.0 : p.time - pts.back().time;
      p.collision_frequency =
          dt > 0 ? 2.0 * double(now.collisions - last.collisions) / (plan.n * dt) : 0.0;
      p.mean_temperature =
          dt > 0 ? 2.0 * (now.ke_integral - last.ke_integral) / (3.0 * plan.n * dt) : t_start;
      p.haff_temperature = haff.temperature(p.time);
      p.guarded = now.guarded_collisions;
      p.obs = measure::cooling_observables(eng.snapshot());
      pts.push_back(p);
      last = now;
      if (k % 10 == 0 || k + 1 == cs.size())
        log(
            fmt::format("c = {:.4g}: t = {:.6g}, T = {:.6g} (Haff {:.6g}), a2 = {:.4f}, "
                        "T_shear / T = {:.3g}",
                        p.collisions, p.time, p.obs.temperature, p.haff_temperature, p.obs.a2,
                        p.obs.shear_temperature / p.obs.temperature));
      if (stop_signal() != 0) {
        exit_code = interrupted_exit_code(stop_signal());
        failure = fmt::format("stopped by {} after {} of {} samples (not resumable: run again)",
                              signal_name(stop_signal()), pts.size(), cs.size());
        break;
      }
    }
  } catch (const CollapseError& err) {
    failure = err.what();
    exit_code = 3;
  }
  if (!failure.empty()) log("error: " + failure);
  const CoolingAnalysis an = analyse_cooling(pts);
  write_file_atomic(dir / "cooling.json", cooling_json(config, pts, an, failure));
  write_final_state(dir, eng.snapshot(), to_toml(config), int64_t(pts.size()));
  log(
      fmt::format("followed Haff's law (|T/T_Haff - 1| <= {}) over {:.3g} decades of T; {}; "
                  "scaling a2 = {:.4f} +- {:.4f} (HCS theory {:.4f})",
                  an.haff_tolerance, an.decades_followed,
                  an.shear_departure_time < 0
                      ? std::string("shear mode stayed with Haff's law")
                      : fmt::format("shear mode left Haff's law at t = {:.6g} (c = {:.4g})",
                                    an.shear_departure_time, an.shear_departure_collisions),
                  an.a2_mean, an.a2_error, a2_theory));
  return exit_code;
}

}  // namespace grangas
