// run/replica.cpp — one replica: fresh or resumed engine, equilibration stages, data sets,
// checkpoints at any moment (see replica.hpp).
#include "run/replica.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "core/errors.hpp"
#include "core/random.hpp"
#include "io/final_state.hpp"
#include "io/trajectory_output.hpp"
#include "measure/sampler.hpp"
#include "run/mixture.hpp"
#include "run/replica_session.hpp"
#include "run/start_state.hpp"

namespace grangas {

namespace {

namespace fs = std::filesystem;

ReplicaState fresh_state(const ReplicaJob& job) {
  ReplicaState st;
  const auto r = uint32_t(job.config.run.replicas);
  st.config_toml = to_toml(job.config);
  st.replica = job.replica;
  st.replicas = r;
  st.seed = replica_seed(job.config.run.seed, job.replica, r);
  st.data_sets = replica_data_sets(uint32_t(job.config.run.data_sets), job.replica, r);
  st.eq = start_equilibration(job.plan, job.config.run.drift_tolerance);
  st.strength = job.plan.strength;
  return st;
}

}  // namespace

fs::path replica_dir(const fs::path& run_dir, uint32_t replica, uint32_t replicas) {
  return replicas <= 1 ? run_dir : run_dir / fmt::format("replica-{}", replica);
}

EngineParams replica_engine_params(const RunPlan& plan, const Config& config, uint64_t seed,
                                   unsigned threads) {
  Config rc = config;
  rc.run.seed = seed;
  EngineParams ep = engine_params(plan, rc);
  ep.threads = threads;
  return ep;
}

Engine fresh_replica_engine(const EngineParams& ep, const Config& config, const RunPlan& plan,
                            uint64_t seed) {
  const StartState start = start_state(config, plan, seed);  // freed before the run goes on
  return Engine(ep, start.pos, start.vel, 0, 0, start.species);
}

ReplicaState run_replica(const ReplicaJob& job, std::optional<LoadedCheckpoint> resume) {
  const RunPlan& plan = job.plan;
  fs::create_directories(job.dir);
  ReplicaState st = resume ? std::move(resume->state) : fresh_state(job);
  if (st.phase == ReplicaPhase::Done) return st;

  EngineParams ep = replica_engine_params(plan, job.config, st.seed, job.engine_threads);
  if (resume && ep.forcing) ep.forcing->strength = st.strength;
  Engine eng = !resume                    ? fresh_replica_engine(ep, job.config, plan, st.seed)
               : !st.engine_state.empty() ? Engine(ep, st.engine_state)
                                          : Engine(ep, st.pos, st.vel, st.time, st.kick_step);
  if (resume) eng.restore_stats(st.stats);
  std::string().swap(st.engine_state);  // the engine holds the state now; checkpoints stream it
  std::vector<Vec3>().swap(st.pos);
  std::vector<Vec3>().swap(st.vel);
  measure::Sampler sampler(job.config.measure, plan.box_length, species_spec(job.config));
  if (resume) sampler.restore(st.sampler);
  // output.snapshots: every data set's positions and velocities (io/trajectory_output.hpp);
  // a resumed replica continues its .part files after the checkpointed data sets.
  TrajectoryOutput trajectory(job.config.output, job.dir, plan.box_length, std::size_t(plan.n),
                              st.config_toml,
                              st.phase == ReplicaPhase::Measuring ? st.sets.size() : 0);
  ReplicaSession session(
      job, st, resume ? resume->newest_ok : true, resume.has_value(),
      [&](const Engine& e) {
        st.kick_step = e.kick_step();
        st.strength = e.noise_strength();
        st.sampler = sampler.state();
      },
      true);
  const Engine::Interrupt& interrupt = session.interrupt();
  const double units = 1.0 + st.data_sets;  // the equilibration counts as one data set
  try {
    while (st.phase == ReplicaPhase::Equilibrating) {
      const double eq_done = std::min(1.0, st.eq.result.stages / 5.0);
      if (!equilibrate_stage(eng, plan, st.eq, job.log, interrupt)) {
        if (session.woken(eng, eq_done / units, "equilibrating")) return st;
        continue;
      }
      session.progress(std::min(1.0, st.eq.result.stages / 5.0) / units, "equilibrating");
      if (st.eq.done) {
        st.phase = ReplicaPhase::Measuring;
        st.t_start = eng.time();
        st.start = eng.stats();
      }
      if (session.boundary(eng)) return st;
    }
    while (st.phase == ReplicaPhase::Measuring) {
      const size_t k = st.sets.size();
      if (k == st.data_sets) {
        st.phase = ReplicaPhase::Done;
        break;
      }
      if (!st.in_set) {
        st.in_set = true;
        st.set_start = eng.stats();
      }
      const EngineStats a = st.set_start;
      // Set k runs from set k - 1's time (or t_start) to its own, both pure functions of k.
      const double t0 = k == 0 ? st.t_start : data_set_time(plan, st.seed, st.t_start, k - 1);
      const double t1 = data_set_time(plan, st.seed, st.t_start, k);
      if (!eng.advance_to(t1, interrupt)) {
        const double part = std::clamp((eng.time() - t0) / (t1 - t0), 0.0, 1.0);
        if (session.woken(eng, (1.0 + k + part) / units,
                          fmt::format("data set {} of {}", k + 1, st.data_sets)))
          return st;
        continue;
      }
      st.in_set = false;
      eng.release_scratch();  // the correlation pass's FFT grid is the peak of the run
      Snapshot snap = eng.snapshot();
      if (job.config.engine.check_overlaps && eng.min_pair_distance_all_pairs() < 1.0 - 1e-9)
        throw std::runtime_error(fmt::format("overlap found at data set {}", k));
      st.sets.push_back(thermo_between(a, eng.stats(), t1 - t0, plan.n, snap, eng.momentum()));
      trajectory.append(snap, int64_t(k));
      sampler.add(std::move(snap));  // consumed: its velocities become the peculiar ones
      session.progress((2.0 + k) / units, fmt::format("T = {:.4f}", st.sets.back().temperature));
      if (st.sets.size() < st.data_sets && session.boundary(eng)) return st;
    }
  } catch (const CollapseError& err) {
    session.collapse(err);
  }
  st.phase = ReplicaPhase::Done;
  trajectory.close();  // publishes trajectory.h5 (and .xyz / .lammpsdump)
  // final.h5: the state to seed the next run from (system.initial), in every replica's dir;
  // before the final checkpoint, so a run that dies in between writes it again on resume.
  write_final_state(job.dir, eng.snapshot(), st.config_toml, int64_t(st.sets.size()));
  session.checkpoint(eng);  // the final one: everything the pooled summary needs
  return st;
}

}  // namespace grangas
