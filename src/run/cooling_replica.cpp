// run/cooling_replica.cpp — one replica of a free-cooling run (see cooling_replica.hpp): the
// elastic equilibration from the lattice, then the inelastic engine sampled on the
// Haff-predicted times, checkpointed at any moment and resumed bit for bit.
#include "run/cooling_replica.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "engine/engine.hpp"
#include "io/atomic_file.hpp"
#include "io/final_state.hpp"
#include "io/trajectory_output.hpp"
#include "run/cooling_state.hpp"
#include "run/mixture.hpp"
#include "run/replica_session.hpp"
#include "run/start_state.hpp"
#include "run/thermo.hpp"
#include "theory/enskog.hpp"
#include "theory/hcs.hpp"

namespace grangas {

namespace {

namespace fs = std::filesystem;

}  // namespace

EngineParams cooling_params(const RunPlan& plan, const Config& c, double t_start, double e) {
  // Scaled to the temperature the engine starts at (the plan's are for forcing.temperature,
  // which a state read from a file need not have).
  RunPlan p = plan;
  p.temperature = t_start;
  p.collision_time = theory::mean_collision_time(plan.volume_fraction, t_start);
  EngineParams ep = engine_params(p, c);
  ep.restitution = e;
  ep.forcing.reset();
  return ep;
}

ReplicaState run_cooling_replica(const ReplicaJob& job, std::optional<LoadedCheckpoint> resume) {
  const Config& config = job.config;
  const RunPlan& plan = job.plan;
  const auto r = uint32_t(config.run.replicas);
  fs::create_directories(job.dir);
  ReplicaState st;
  CoolingProgress prog;
  if (resume) {
    st = std::move(resume->state);
    prog = decode_cooling_progress(st.protocol_state, size_t(config.run.cooling_samples));
  } else {
    st.config_toml = to_toml(config);
    st.replica = job.replica;
    st.replicas = r;
    st.seed = replica_seed(config.run.seed, job.replica, r);
  }
  if (st.phase == ReplicaPhase::Done) return st;
  const double e = plan.restitution;
  ReplicaSession session(
      job, st, resume ? resume->newest_ok : true, resume.has_value(),
      [&](const Engine&) { st.protocol_state = encode_cooling_progress(prog); },
      false);  // the engine state alone: a cooling checkpoint holds no particles by id
  const Engine::Interrupt& interrupt = session.interrupt();
  // Work in collisions per particle: the elastic equilibration's, then the cooling's.
  const bool elastic = config.system.initial.empty() && config.run.equilibration > 0;
  const double eq_work = elastic ? config.run.equilibration : 0.0;
  const double work = eq_work + config.run.cooling_collisions;
  auto per_particle = [&](const Engine& eng) {
    return 2.0 * double(eng.stats().collisions) / plan.n;
  };

  if (st.phase == ReplicaPhase::Equilibrating) {
    EngineParams ep = cooling_params(plan, config, plan.temperature, 1.0);
    // Elastic for every pair of a mixture too.
    if (!ep.mixture.empty()) ep.mixture.restitution.assign(ep.mixture.restitution.size(), 1.0);
    ep.threads = job.engine_threads;
    std::optional<StartState> start;
    if (!resume) start = start_state(config, plan, st.seed);
    if (!resume && !elastic) {
      // A cooling run from a file cools at once; a mixture's T weighs each grain by its mass.
      Snapshot s0;
      s0.vel = start->vel;
      if (!start->species.empty()) {
        s0.species = start->species;
        s0.species_mass = run_species(config).mass;
        s0.species_diameter = run_species(config).diameter;
      }
      prog.t_start = s0.has_species() ? mixture_temperature_of(s0) : temperature_of(s0.vel);
      st.pos = std::move(start->pos);
      st.vel = std::move(start->vel);
    } else {
      // The usual equilibrated start: elastic dynamics from the lattice (no forcing, e = 1).
      Engine el = resume ? Engine(ep, st.engine_state)
                         : Engine(ep, start->pos, start->vel, 0, 0, start->species);
      start.reset();
      if (resume) el.restore_stats(st.stats);
      while (!el.advance_to(plan.equilibration_time, interrupt))
        if (session.woken(el, std::min(per_particle(el), eq_work) / work, "elastic equilibration"))
          return st;
      el.state_by_id(st.pos, st.vel);
      // A mixture's T weighs each grain by its mass, as the engine's energies do.
      const Snapshot snap = el.snapshot();
      prog.t_start = snap.has_species() ? mixture_temperature_of(snap) : temperature_of(st.vel);
      job.log(fmt::format("elastic equilibration: {} collisions per particle", per_particle(el)));
      session.progress(eq_work / work, "elastic equilibration");
    }
  }
  const double a2_theory = theory::a2_hcs(3, e);
  const theory::HaffLaw haff = theory::haff_law(e, plan.volume_fraction, prog.t_start, a2_theory);
  EngineParams ep = cooling_params(plan, config, prog.t_start, e);
  ep.threads = job.engine_threads;
  Engine eng = st.phase == ReplicaPhase::Measuring
                   ? Engine(ep, st.engine_state)
                   : Engine(ep, st.pos, st.vel, 0.0, 0, start_species(config, st.seed));
  if (st.phase == ReplicaPhase::Measuring) {
    eng.restore_stats(st.stats);
  } else {
    job.log(
        fmt::format("Haff's law: T0 = {:.6g}, t0 = {:.6g}, {:.6g} per collision per particle; "
                    "L = {:.4g} vs shear-mode L_c = {:.4g}",
                    prog.t_start, haff.t0, haff.gamma, plan.box_length,
                    theory::shear_critical_box_length(e, plan.volume_fraction, a2_theory)));
    st.phase = ReplicaPhase::Measuring;
  }
  std::string().swap(st.engine_state);
  std::vector<Vec3>().swap(st.pos);
  std::vector<Vec3>().swap(st.vel);
  // output.snapshots: one frame per sample; a resumed replica continues after its samples.
  TrajectoryOutput trajectory(config.output, job.dir, plan.box_length, std::size_t(plan.n),
                              st.config_toml, prog.pts.size());

  const std::vector<double> cs =
      cooling_schedule(config.run.cooling_collisions, config.run.cooling_samples);
  auto status = [&](size_t k) { return fmt::format("sample {} of {}", k + 1, cs.size()); };
  try {
    for (size_t k = prog.pts.size(); k < cs.size(); ++k) {
      // Haff's law in collisions per particle, c = (2 / gamma) ln(1 + t / t0), inverted.
      const double t = haff.t0 * std::expm1(0.5 * haff.gamma * cs[k]);
      bool stopped = false;
      while (k > 0 && !eng.advance_to(t, interrupt))
        if (session.woken(eng, (eq_work + per_particle(eng)) / work, status(k))) {
          stopped = true;
          break;
        }
      if (stopped) return st;
      const EngineStats now = eng.stats();
      CoolingPoint p;
      p.time = eng.time();
      p.collisions = 2.0 * double(now.collisions) / plan.n;
      p.total_collisions = now.collisions;
      p.ke_integral = now.ke_integral;
      const CoolingPoint* last = prog.pts.empty() ? nullptr : &prog.pts.back();
      const double dt = last ? p.time - last->time : 0.0;
      p.collision_frequency =
          dt > 0 ? 2.0 * double(now.collisions - last->total_collisions) / (plan.n * dt) : 0.0;
      p.mean_temperature =
          dt > 0 ? 2.0 * (now.ke_integral - last->ke_integral) / (3.0 * plan.n * dt) : prog.t_start;
      p.haff_temperature = haff.temperature(p.time);
      p.guarded = now.guarded_collisions;
      const Snapshot snap = eng.snapshot();
      p.obs = measure::cooling_observables(snap);
      trajectory.append(snap, int64_t(k));
      prog.pts.push_back(p);
      if (k % 10 == 0 || k + 1 == cs.size())
        job.log(
            fmt::format("c = {:.4g}: t = {:.6g}, T = {:.6g} (Haff {:.6g}), a2 = {:.4f}, "
                        "T_shear / T = {:.3g}",
                        p.collisions, p.time, p.obs.temperature, p.haff_temperature, p.obs.a2,
                        p.obs.shear_temperature / p.obs.temperature));
      session.progress(k + 1 == cs.size() ? 1.0 : (eq_work + p.collisions) / work,
                       fmt::format("T = {:.4g}", p.obs.temperature));
      if (k + 1 < cs.size() && session.woken(eng, (eq_work + p.collisions) / work, status(k + 1)))
        return st;
    }
  } catch (const CollapseError& err) {
    session.collapse(err);
  }
  st.phase = ReplicaPhase::Done;
  trajectory.close();  // publishes trajectory.h5 (and .xyz / .lammpsdump)
  write_file_atomic(job.dir / "cooling.json", cooling_replica_json(config, prog.pts, st.failure));
  write_final_state(job.dir, eng.snapshot(), st.config_toml, int64_t(prog.pts.size()));
  session.checkpoint(eng);  // the final one: a resume of a finished run rewrites nothing
  session.progress(1.0, "done");
  return st;
}

std::vector<CoolingPoint> cooling_points(const ReplicaState& st, const Config& config) {
  return decode_cooling_progress(st.protocol_state, size_t(config.run.cooling_samples)).pts;
}

std::string cooling_replica_json(const Config& config, const std::vector<CoolingPoint>& pts,
                                 const std::string& failure) {
  const CoolingAnalysis an = analyse_cooling(pts, config);
  return cooling_json(config, pts, an, failure);
}

}  // namespace grangas
