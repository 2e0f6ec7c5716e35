// run/replica.cpp — one replica: fresh or resumed engine, equilibration stages, data sets,
// checkpoints at any moment (see replica.hpp).
#include "run/replica.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "core/errors.hpp"
#include "core/random.hpp"
#include "engine/initial_state.hpp"
#include "io/trajectory_output.hpp"
#include "measure/sampler.hpp"
#include "run/stop.hpp"

namespace grangas {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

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

ReplicaState run_replica(const ReplicaJob& job, std::optional<LoadedCheckpoint> resume) {
  const Clock::time_point wall0 = Clock::now();
  const RunPlan& plan = job.plan;
  fs::create_directories(job.dir);
  ReplicaState st = resume ? std::move(resume->state) : fresh_state(job);
  CheckpointWriter writer(job.dir, resume ? resume->newest_ok : true);
  if (st.phase == ReplicaPhase::Done) return st;
  const double wall_before = st.wall_seconds;

  Config rc = job.config;
  rc.run.seed = st.seed;
  EngineParams ep = engine_params(plan, rc);
  if (resume && ep.forcing) ep.forcing->strength = st.strength;
  Engine eng = !resume                    ? Engine(ep, lattice_positions(plan.n, plan.box_length),
                                                   maxwellian_velocities(plan.n, plan.temperature, st.seed))
               : !st.engine_state.empty() ? Engine(ep, st.engine_state)
                                          : Engine(ep, st.pos, st.vel, st.time, st.kick_step);
  if (resume) eng.restore_stats(st.stats);
  st.engine_state.clear();  // up to date only when a checkpoint is written
  measure::Sampler sampler(job.config.measure, plan.box_length);
  if (resume) sampler.restore(st.sampler);
  // output.snapshots: every data set's positions and velocities (io/trajectory_output.hpp);
  // a resumed replica continues its .part files after the checkpointed data sets.
  TrajectoryOutput trajectory(job.config.output, job.dir, plan.box_length, std::size_t(plan.n),
                              st.config_toml,
                              st.phase == ReplicaPhase::Measuring ? st.sets.size() : 0);

  Clock::time_point last_checkpoint = Clock::now();
  auto checkpoint = [&] {
    const Snapshot snap = eng.snapshot();
    st.pos.assign(snap.pos.size(), Vec3{0, 0, 0});
    st.vel.assign(snap.vel.size(), Vec3{0, 0, 0});
    for (size_t k = 0; k < snap.id.size(); ++k) {
      st.pos[snap.id[k]] = snap.pos[k];
      st.vel[snap.id[k]] = snap.vel[k];
    }
    st.time = eng.time();
    st.kick_step = eng.kick_step();
    st.strength = eng.noise_strength();
    st.stats = eng.stats();
    st.engine_state = eng.save_state();
    st.sampler = sampler.state();
    st.wall_seconds = wall_before + seconds_since(wall0);
    writer.write(st);
    st.engine_state.clear();
    ++st.sequence;
    last_checkpoint = Clock::now();
  };
  // At a boundary: checkpoint when due or when asked to stop; true = stop here.
  auto boundary = [&] {
    const bool stop = stop_signal() != 0;
    if (stop || seconds_since(last_checkpoint) >= job.config.output.checkpoint_seconds)
      checkpoint();
    return stop;
  };
  const double units = 1.0 + st.data_sets;
  // Inside an interval the engine wakes up every `wake` seconds of wall time (its predicate
  // is read every few thousand events and never changes the trajectory); then a stop is
  // honoured, a due checkpoint written, progress reported, wherever the run is (issue 13).
  const double wake = std::min({0.5, job.config.output.checkpoint_seconds,
                                std::max(0.05, job.config.output.progress_seconds)});
  Clock::time_point last_wake = Clock::now();
  const Engine::Interrupt interrupt = [&] {
    return stop_signal() != 0 || seconds_since(last_wake) >= wake;
  };
  // After an interrupted advance: true = stop here (a checkpoint of this moment is written).
  auto woken = [&](double done_units, const std::string& status) {
    last_wake = Clock::now();
    if (boundary()) return true;
    job.progress(done_units / units, status);
    return false;
  };
  try {
    while (st.phase == ReplicaPhase::Equilibrating) {
      const double eq_done = std::min(1.0, st.eq.result.stages / 5.0);
      if (!equilibrate_stage(eng, plan, st.eq, job.log, interrupt)) {
        if (woken(eq_done, "equilibrating")) return st;
        continue;
      }
      job.progress(std::min(1.0, st.eq.result.stages / 5.0) / units, "equilibrating");
      if (st.eq.done) {
        st.phase = ReplicaPhase::Measuring;
        st.t_start = eng.time();
        st.start = eng.stats();
      }
      if (boundary()) return st;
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
      // Absolute target times (no accumulated round-off): set k ends at t_start + (k+1) dt.
      const double t_begin = st.t_start + double(k) * plan.data_set_interval;
      if (!eng.advance_to(st.t_start + double(k + 1) * plan.data_set_interval, interrupt)) {
        const double part = std::clamp((eng.time() - t_begin) / plan.data_set_interval, 0.0, 1.0);
        if (woken(1.0 + k + part, fmt::format("data set {} of {}", k + 1, st.data_sets))) return st;
        continue;
      }
      st.in_set = false;
      const Snapshot snap = eng.snapshot();
      if (job.config.engine.check_overlaps && eng.min_pair_distance_all_pairs() < 1.0 - 1e-9)
        throw std::runtime_error(fmt::format("overlap found at data set {}", k));
      st.sets.push_back(
          thermo_between(a, eng.stats(), plan.data_set_interval, plan.n, snap, eng.momentum()));
      sampler.add(snap);
      trajectory.append(snap, int64_t(k));
      job.progress((2.0 + k) / units, fmt::format("T = {:.4f}", st.sets.back().temperature));
      if (st.sets.size() < st.data_sets && boundary()) return st;
    }
  } catch (const CollapseError& err) {
    st.failure = err.what();
    st.exit_code = 3;
    st.phase = ReplicaPhase::Done;
    job.log(std::string("error: ") + st.failure);
  }
  st.phase = ReplicaPhase::Done;
  trajectory.close();  // publishes trajectory.h5 (and .xyz / .lammpsdump)
  checkpoint();        // the final one: everything the pooled summary needs
  return st;
}

}  // namespace grangas
