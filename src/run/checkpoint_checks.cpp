// run/checkpoint_checks.cpp — a decoded checkpoint checked for meaning (checkpoint_checks.hpp).
#include "run/checkpoint_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "core/errors.hpp"
#include "io/error_text.hpp"
#include "measure/sampler.hpp"
#include "run/replica.hpp"

namespace grangas {

namespace {

// Error lines quote at most ~80 characters of an offending value (io/error_text.hpp).
std::string quote(const std::string& s) {
  return quote_value(s);
}

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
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

// Smallest pair distance below `limit`, found on a cell grid of cells >= 1 wide (spheres of
// diameter 1 overlap only within neighbouring cells): O(N). Returns limit if none is closer.
double closest_pair_below(const std::vector<Vec3>& pos, double l, double limit) {
  // Cells at least 1 wide, about 8 per particle at most (a dilute gas needs no fine grid).
  const double cap = 2.0 * std::cbrt(double(pos.size())) + 3.0;
  const auto m = uint32_t(std::clamp(std::floor(l), 1.0, std::min(cap, 1023.0)));
  const double w = l / m;
  const size_t cells = size_t(m) * m * m;
  std::vector<uint32_t> head(cells, UINT32_MAX), next(pos.size(), UINT32_MAX);
  auto cell = [&](double x) { return std::min(m - 1, uint32_t(std::max(0.0, x / w))); };
  for (uint32_t i = 0; i < pos.size(); ++i) {
    const size_t c = cell(pos[i].x) + m * (cell(pos[i].y) + size_t(m) * cell(pos[i].z));
    next[i] = head[c];
    head[c] = i;
  }
  double best = limit;
  const int reach = m >= 3 ? 1 : 0;  // m < 3: every particle is in one cell per axis anyway
  for (uint32_t i = 0; i < pos.size(); ++i) {
    const int cx = int(cell(pos[i].x)), cy = int(cell(pos[i].y)), cz = int(cell(pos[i].z));
    for (int dz = -reach; dz <= reach; ++dz)
      for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -reach; dx <= reach; ++dx) {
          auto wrap = [&](int c) { return uint32_t((c + int(m)) % int(m)); };
          const size_t c = wrap(cx + dx) + m * (wrap(cy + dy) + size_t(m) * wrap(cz + dz));
          for (uint32_t j = head[c]; j != UINT32_MAX; j = next[j]) {
            if (j <= i) continue;
            Vec3 d = pos[j] - pos[i];
            for (int k = 0; k < 3; ++k) d[k] -= l * std::round(d[k] / l);  // minimum image
            best = std::min(best, norm(d));
          }
        }
  }
  return best;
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
                   (plan.forced ? plan.kick_interval : 0.0)) * (1 + 1e-12)))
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

  // Particles: finite, inside the box [0, L), no overlaps.
  const double l = plan.box_length;
  for (uint32_t i = 0; i < plan.n; ++i) {
    const Vec3& p = s.pos[i];
    if (!finite(p) || !finite(s.vel[i]))
      refuse(fmt::format("particle {} has a position or velocity that is not finite", i));
    if (!(p.x >= 0 && p.x < l && p.y >= 0 && p.y < l && p.z >= 0 && p.z < l))
      refuse(fmt::format("particle {} at ({}, {}, {}) is outside the box [0, {})", i, p.x, p.y, p.z,
                         l));
  }
  // The engine keeps pairs at >= 1 - 1e-9 (round-off of the contact times); 1e-6 is a margin.
  const double closest = closest_pair_below(s.pos, l, 1.0 - 1e-6);
  if (closest < 1.0 - 1e-6)
    refuse(fmt::format("two spheres overlap (centres {:.6g} apart, diameter 1)", closest));

  // The sampler state must be one that this configuration's sampler can take back.
  try {
    measure::Sampler sampler(config.measure, plan.box_length);
    sampler.restore(s.sampler);
  } catch (const std::invalid_argument& e) {
    refuse(std::string("sampler state: ") + quote(e.what()));
  }

  // The engine state must decode and be the engine of these particles, bit for bit.
  if (!s.engine_state.empty()) {
    Config rc = config;
    rc.run.seed = s.seed;
    EngineParams ep = engine_params(plan, rc);
    try {
      const Engine eng(ep, s.engine_state);
      const Snapshot snap = eng.snapshot();
      bool same = eng.size() == plan.n && eng.time() == s.time && eng.kick_step() == s.kick_step &&
                  eng.noise_strength() == s.strength;
      for (uint32_t k = 0; same && k < snap.id.size(); ++k)
        same = std::memcmp(&snap.pos[k], &s.pos[snap.id[k]], sizeof(Vec3)) == 0 &&
               std::memcmp(&snap.vel[k], &s.vel[snap.id[k]], sizeof(Vec3)) == 0;
      if (!same) refuse("the engine state is not that of the stored particles");
    } catch (const std::invalid_argument& e) {
      refuse(quote(e.what()));
    }
  }
}

}  // namespace grangas
