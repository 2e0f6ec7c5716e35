// run/checkpoint_checks.cpp — a decoded checkpoint checked for meaning (checkpoint_checks.hpp).
#include "run/checkpoint_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <stdexcept>

#include "core/errors.hpp"
#include "io/error_text.hpp"
#include "io/particle_check.hpp"
#include "measure/sampler.hpp"
#include "run/mixture.hpp"
#include "run/replica.hpp"

namespace grangas {

namespace {

// Error lines quote at most ~80 characters of an offending value (io/error_text.hpp).
std::string quote(const std::string& s) {
  return quote_value(s);
}

bool stats_ok(const EngineStats& s) {
  return std::isfinite(s.injected_energy) && s.injected_energy >= 0 &&
         std::isfinite(s.dissipated_energy) && s.dissipated_energy >= 0 &&
         std::isfinite(s.virial) && s.virial >= 0 && std::isfinite(s.ke_integral) &&
         s.ke_integral >= 0 && s.guarded_collisions <= s.collisions && s.kicks >= s.kick_events;
}

// Counters only grow: `later` was taken after `earlier`.
bool not_before(const EngineStats& later, const EngineStats& earlier) {
  return later.collisions >= earlier.collisions && later.cell_crossings >= earlier.cell_crossings &&
         later.kicks >= earlier.kicks && later.kick_events >= earlier.kick_events &&
         later.rebuilds >= earlier.rebuilds && later.injected_energy >= earlier.injected_energy &&
         later.dissipated_energy >= earlier.dissipated_energy && later.virial >= earlier.virial &&
         later.ke_integral >= earlier.ke_integral;
}

// The engine state's own counters are those recorded beside it (both taken at one moment).
bool same_stats(const EngineStats& a, const EngineStats& b) {
  return a.collisions == b.collisions && a.guarded_collisions == b.guarded_collisions &&
         a.cell_crossings == b.cell_crossings && a.stale_events == b.stale_events &&
         a.tc_elastic == b.tc_elastic && a.approach_speed == b.approach_speed &&
         a.kicks == b.kicks && a.kick_events == b.kick_events && a.rebuilds == b.rebuilds &&
         std::memcmp(&a.injected_energy, &b.injected_energy, sizeof(double)) == 0 &&
         std::memcmp(&a.dissipated_energy, &b.dissipated_energy, sizeof(double)) == 0 &&
         std::memcmp(&a.virial, &b.virial, sizeof(double)) == 0 &&
         std::memcmp(&a.ke_integral, &b.ke_integral, sizeof(double)) == 0;
}

}  // namespace

void check_checkpoint_meaning(const ReplicaState& s, const Config& config, const RunPlan& plan,
                              uint32_t replica) {
  auto refuse = [](const std::string& why) {
    throw InputError("fails the meaning checks: " + why);
  };
  const auto r = uint32_t(config.run.replicas);
  const uint32_t sets = replica_data_sets(uint32_t(config.run.data_sets), replica, r);
  if (s.replica != replica || s.replicas != r ||
      s.seed != replica_seed(config.run.seed, replica, r))
    refuse(fmt::format("replica {} of {} with seed {} (config: replica {} of {}, seed {})",
                       s.replica, s.replicas, s.seed, replica, r,
                       replica_seed(config.run.seed, replica, r)));
  if (s.data_sets != sets || s.sets.size() > sets)
    refuse(fmt::format("{} data sets planned, {} done (config: {})", s.data_sets, s.sets.size(),
                       sets));
  if (s.pos.size() != plan.n || s.vel.size() != plan.n)
    refuse(fmt::format("{} particles (config: {})", s.pos.size(), plan.n));
  if (s.phase == ReplicaPhase::Done && s.sets.size() != sets && s.failure.empty())
    refuse("finished with data sets missing and no failure");
  if (s.phase != ReplicaPhase::Equilibrating && !s.eq.done)
    refuse("measuring before the equilibration was done");
  if (s.phase == ReplicaPhase::Equilibrating && !s.sets.empty())
    refuse("data sets recorded during the equilibration");
  if (s.exit_code != 0 && s.exit_code != 3) refuse(fmt::format("exit code {}", s.exit_code));
  if (s.failure.size() > 4096) refuse("failure message of " + quote(s.failure));
  if (!(std::isfinite(s.wall_seconds) && s.wall_seconds >= 0)) refuse("wall time not finite");

  // Times and kicks: kick k happens at (k + 1) dt, so kick_step dt <= time <= (kick_step + 1) dt.
  if (!(std::isfinite(s.time) && s.time >= 0 && std::isfinite(s.t_start) && s.t_start >= 0 &&
        s.t_start <= s.time))
    refuse(fmt::format("times t = {}, t_start = {}", s.time, s.t_start));
  if (!(std::isfinite(s.strength) && s.strength >= 0)) refuse("noise strength not finite");
  if (plan.forced) {
    const double dt = plan.kick_interval;
    if (!(double(s.kick_step) * dt <= s.time * (1 + 1e-12) &&
          s.time <= double(s.kick_step + 1) * dt * (1 + 1e-12)))
      refuse(fmt::format("kick step {} at t = {} (kicks every {})", s.kick_step, s.time, dt));
  } else if (s.kick_step != 0) {
    refuse("kicks without forcing");
  }
  if (s.phase != ReplicaPhase::Equilibrating &&
      // Data sets sit up to one kick interval past k dt (off the kick phase, replica.cpp).
      !(s.time <= (s.t_start + double(sets) * plan.data_set_interval +
                   (plan.forced ? plan.kick_interval : 0.0)) *
                      (1 + 1e-12)))
    refuse(fmt::format("t = {} beyond the last data set", s.time));
  if (!stats_ok(s.stats) || !stats_ok(s.start) || !not_before(s.stats, s.start) ||
      (s.in_set && !(stats_ok(s.set_start) && not_before(s.stats, s.set_start))))
    refuse("engine counters out of range or out of order");
  if (s.eq.in_stage && !(std::isfinite(s.eq.stage_t0) && s.eq.stage_t0 <= s.time))
    refuse("equilibration stage start out of range");
  for (const Thermo& t : s.sets)
    if (!(std::isfinite(t.temperature) && t.temperature >= 0 && std::isfinite(t.mean_temperature) &&
          std::isfinite(t.collision_frequency) && std::isfinite(t.pressure) &&
          std::isfinite(t.injected_rate) && std::isfinite(t.dissipated_rate) &&
          std::isfinite(t.momentum)))
      refuse("a data-set record is not finite");

  // The engine state must decode and be the engine of these particles, bit for bit. It is
  // decoded once, here, for a mixture's species too; what it finds is reported after the
  // particle, counter and sampler checks, which name a damaged particle or counter first.
  std::optional<std::string> engine_problem;
  std::vector<double> radius;  // a mixture's radii by id (its engine state holds the species)
  if (!s.engine_state.empty()) {
    Config rc = config;
    rc.run.seed = s.seed;
    try {
      const Engine eng(engine_params(plan, rc), s.engine_state);
      const Snapshot snap = eng.snapshot();
      bool same = eng.size() == plan.n && eng.time() == s.time && eng.kick_step() == s.kick_step &&
                  eng.noise_strength() == s.strength && same_stats(eng.stats(), s.stats) &&
                  snap.id.size() == s.pos.size();
      for (uint32_t k = 0; same && k < snap.id.size(); ++k)
        same = snap.id[k] < s.pos.size() &&
               std::memcmp(&snap.pos[k], &s.pos[snap.id[k]], sizeof(Vec3)) == 0 &&
               std::memcmp(&snap.vel[k], &s.vel[snap.id[k]], sizeof(Vec3)) == 0;
      if (!same) engine_problem = "the engine state is not that of the stored particles";
      if (snap.has_species() && snap.id.size() == s.pos.size()) {
        radius.assign(s.pos.size(), 0.5);
        for (size_t k = 0; k < snap.id.size(); ++k)
          if (snap.id[k] < radius.size())
            radius[snap.id[k]] = 0.5 * snap.species_diameter[snap.species[k]];
      }
    } catch (const std::invalid_argument& e) {
      engine_problem = quote(e.what());
    }
  }

  // Particles: the shared check (finite, inside the box [0, L), no overlaps); the engine keeps
  // pairs at >= sigma_ij (1 - 1e-9) (round-off of the contact times), 1e-6 is a margin; a
  // mixture's pairs touch at sigma_ij = (sigma_i + sigma_j) / 2.
  std::vector<Vec3> pos = s.pos;
  if (const auto problem = particle_problem(
          pos, s.vel, plan.box_length,
          {.wrap = false, .min_distance = 1 - 1e-6, .radius = radius.empty() ? nullptr : &radius}))
    refuse(*problem);
  check_checkpoint_counters(s, config, plan);

  // The sampler state must be one that this configuration's sampler can take back.
  try {
    measure::Sampler sampler(config.measure, plan.box_length, species_spec(config));
    sampler.restore(s.sampler);
  } catch (const std::invalid_argument& e) {
    refuse(std::string("sampler state: ") + quote(e.what()));
  }
  if (engine_problem) refuse(*engine_problem);
}

}  // namespace grangas
