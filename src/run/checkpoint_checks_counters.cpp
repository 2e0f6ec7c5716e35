// run/checkpoint_checks_counters.cpp — a checkpoint's counters, energies and records checked
// against what their neighbours imply (checkpoint_checks.hpp).
//
// A checksum can be recomputed over any edit, so each recorded number is held to a bound that
// the others imply, never to a guess of its own:
// * energy: E(t) = E0 + I(t) - D(t) exactly (kicks add, collisions remove exactly what the
//   counters record), so no kinetic energy of the run exceeded E_max = E_now + D, no speed
//   sqrt(2 E_max) and no temperature 2 E_max / (3 N) (Eq. 6: T <= <v^2> / 3); for a start from
//   the lattice (E0 known from config and seed) the balance itself is checked;
// * collisions: the collapse detector lets no 2^20 collisions of a segment pass in less than
//   the collapse window (engine/engine.cpp), which bounds them by time and N; every collision
//   counts once in one approach-speed bin, every kick event kicks N_k particles at kick_step;
//   crossings: a particle no faster than sqrt(2 E_max) crosses a cell (>= 1 wide) at most
//   once per unit of distance per axis;
// * records: each data set's counts are differences of the cumulative counters over its own
//   interval, so they sum to at most the counters' growth since the measurement began.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "core/errors.hpp"
#include "run/checkpoint_checks.hpp"
#include "run/mixture.hpp"
#include "run/replica.hpp"
#include "run/start_state.hpp"

namespace grangas {

namespace {

[[noreturn]] void refuse(const std::string& why) {
  throw InputError("fails the meaning checks: " + why);
}

bool finite_in(double x, double lo, double hi) {
  return std::isfinite(x) && x >= lo && x <= hi;
}

// (1/2) sum m v^2; `mass` by id, empty for unit masses (the engine's energies are in m v^2).
double kinetic(const std::vector<Vec3>& vel, const std::vector<double>& mass = {}) {
  double s = 0;
  for (size_t i = 0; i < vel.size(); ++i) s += (mass.empty() ? 1.0 : mass[i]) * norm2(vel[i]);
  return 0.5 * s;
}

uint64_t bin_sum(const EngineStats& s) {
  return std::accumulate(s.approach_speed.begin(), s.approach_speed.end(), uint64_t(0),
                         [](uint64_t a, uint64_t b) { return a + std::min(b, uint64_t(1) << 62); });
}

}  // namespace

void check_checkpoint_counters(const ReplicaState& s, const Config& config, const RunPlan& plan) {
  const double n = plan.n, t = s.time;
  const EngineStats& c = s.stats;
  // Round-off of the running sums: one relative 2^-52 per addition, with a floor of 1e-6.
  const double ops = double(c.collisions) + double(c.kick_events) + n;
  const double tol = 1e-6 + ops * 0x1p-52;
  // A mixture's masses by id: the species its start dealt over the ids (run/start_state.hpp).
  std::optional<StartState> s0;
  if (config.system.initial.empty() || !config.species.empty())
    s0 = start_state(config, plan, s.seed);
  std::vector<double> mass;
  double m_min = 1;
  if (!config.species.empty() && s0 && s0->species.size() == s.vel.size()) {
    const RunSpecies sp = run_species(config);
    for (uint8_t k : s0->species) mass.push_back(sp.mass.at(k));
    m_min = *std::min_element(sp.mass.begin(), sp.mass.end());
  }
  const double e_now = kinetic(s.vel, mass);
  const double e_max = (e_now + c.dissipated_energy) * (1 + tol) + 1e-300;
  const double v_max = std::sqrt(2 * e_max / m_min);  // the lightest grain holding it all
  const double t_max = 2 * e_max / (3 * n);

  if (!config.system.initial.empty()) {
    // E0 is that of a file the run read once; the bounds below need no E0.
  } else {
    const double e0 = kinetic(s0->vel, mass);
    const double balance = e0 + c.injected_energy - c.dissipated_energy;
    if (!(std::abs(e_now - balance) <= tol * (e0 + c.injected_energy + c.dissipated_energy)))
      refuse(
          fmt::format("kinetic energy {:.9g} but start {:.9g} + injected {:.9g} - dissipated "
                      "{:.9g} = {:.9g}",
                      e_now, e0, c.injected_energy, c.dissipated_energy, balance));
  }

  // Segments: one per advance_to call and per reorder interval (2 tau), calls per stage, data
  // set and session: the 2^20 collisions a segment may take before its first collapse check.
  const double tau = plan.collision_time;
  const double segments =
      t / tau + 4.0 * 100 + double(s.data_sets) + 2.0 * double(s.sequence) + 256;
  const double window = engine_params(plan, config).collapse_window;
  const double max_collisions = 1048576.0 * ((window > 0 ? t / window : 0.0) + segments);
  for (const EngineStats* st : {&s.stats, &s.start, &s.set_start, &s.eq.a, &s.eq.b}) {
    if (st != &s.stats && !(st->collisions <= c.collisions)) refuse("engine counters out of order");
    if (!(double(st->collisions) <= max_collisions))
      refuse(
          fmt::format("{} collisions by t = {:.6g} (at most {:.3g} with N = {} and the collapse "
                      "bound)",
                      st->collisions, t, max_collisions, plan.n));
    if (bin_sum(*st) > st->collisions || st->tc_elastic > st->collisions)
      refuse(
          fmt::format("approach-speed or elastic counts exceed the {} collisions", st->collisions));
    if (plan.forced ? (st->kick_events > s.kick_step ||
                       st->kicks != st->kick_events * uint64_t(plan.kicked))
                    : (st->kicks != 0 || st->kick_events != 0))
      refuse(fmt::format("{} kicks in {} kick events at kick step {} ({} per event)", st->kicks,
                         st->kick_events, s.kick_step, plan.forced ? plan.kicked : 0));
    if (!(double(st->cell_crossings) <= 3 * n * (v_max * t + segments)))
      refuse(fmt::format("{} cell crossings by t = {:.6g} at speeds below {:.6g}",
                         st->cell_crossings, t, v_max));
    if (!(double(st->rebuilds) <= double(st->kick_events) + segments))
      refuse(fmt::format("{} rebuilds", st->rebuilds));
    if (!(st->ke_integral <= e_max * t * (1 + tol) + 1e-300) ||
        !(st->virial <= 2 * v_max * double(st->collisions) * (1 + tol) + 1e-300))
      refuse("kinetic-energy integral or virial beyond what the energy allows");
  }
  if (plan.forced && c.kick_events != s.kick_step)
    refuse(fmt::format("{} kick events at kick step {}", c.kick_events, s.kick_step));

  // The equilibration's result.
  const EquilibrationResult& eq = s.eq.result;
  if (!finite_in(eq.temperature, s.eq.done ? 1e-300 : 0.0, t_max) ||
      !finite_in(eq.strength, 0, 1e300) || !std::isfinite(eq.drift) ||
      !finite_in(eq.drift_allowed, 0, 1e300))
    refuse(
        fmt::format("equilibration T = {} (at most {:.6g} by the energy), F = {}, drift {} of {}",
                    eq.temperature, t_max, eq.strength, eq.drift, eq.drift_allowed));

  // The engine runs with the F the equilibration holds (equilibrate.cpp sets both at once).
  if (plan.forced && !(s.strength == eq.strength))
    refuse(fmt::format("F in use {} is not the equilibration's {}", s.strength, eq.strength));

  // Data sets: each is its own interval [t0, t1], both pure functions of k (replica.cpp).
  double sum_coll = 0, sum_inj = 0, sum_dis = 0, sum_vir = 0;
  const double d_coll = double(c.collisions - s.start.collisions);
  for (size_t k = 0; k < s.sets.size(); ++k) {
    const Thermo& r = s.sets[k];
    const double t0 = k == 0 ? s.t_start : data_set_time(plan, s.seed, s.t_start, k - 1);
    const double t1 = data_set_time(plan, s.seed, s.t_start, k);
    const double dt = t1 - t0;
    auto bad = [&](const char* what, double v) {
      refuse(fmt::format("data set {}: {} = {} out of range (T at most {:.6g} by the energy)", k,
                         what, v, t_max));
    };
    if (!(r.time == t1 || r.time == 0)) bad("time", r.time);  // 0: sets of version-2 files
    if (!finite_in(r.temperature, 0, t_max)) bad("temperature", r.temperature);
    if (!finite_in(r.mean_temperature, 1e-300, t_max)) bad("mean temperature", r.mean_temperature);
    if (!finite_in(r.collision_frequency, 0, 2 * d_coll * (1 + tol) / (n * dt) + 1e-300))
      bad("collision frequency", r.collision_frequency);
    if (!finite_in(r.collision_frequency_fast, 0, r.collision_frequency * (1 + 1e-12)))
      bad("fast collision frequency", r.collision_frequency_fast);
    const double kint = 1.5 * n * dt * r.mean_temperature;
    if (!finite_in(r.pressure, 1 - 1e-9,
                   1 + (c.virial - s.start.virial) * (1 + tol) / (2 * kint) + 1e-9))
      bad("pressure", r.pressure);
    if (!finite_in(
            r.dissipated_rate, 0,
            (c.dissipated_energy - s.start.dissipated_energy) * (1 + tol) / (n * dt) + 1e-300))
      bad("dissipated rate", r.dissipated_rate);
    const double inj = (c.injected_energy - s.start.injected_energy) * (1 + tol) / (n * dt);
    if (!finite_in(r.injected_rate, -inj - 1e-300, inj + 1e-300))
      bad("injected rate", r.injected_rate);
    if (!finite_in(r.momentum, 0, std::sqrt(2 * n * e_max) * (1 + 1e-9)))
      bad("momentum", r.momentum);
    if (!finite_in(r.guarded_fraction, 0, 1) || !finite_in(r.tc_fraction, 0, 1))
      bad("elastic fraction", r.guarded_fraction);
    double bins = 0;
    for (double b : r.approach_speed) {
      if (!finite_in(b, 0, d_coll)) bad("approach-speed count", b);
      bins += b;
    }
    if (!(bins <= d_coll)) bad("approach-speed total", bins);
    sum_coll += 0.5 * r.collision_frequency * n * dt;
    sum_inj += r.injected_rate * n * dt;
    sum_dis += r.dissipated_rate * n * dt;
    sum_vir += 2 * kint * (r.pressure - 1);
  }
  // The sets partition [t_start, t_last] <= [t_start, now]: their counts sum to at most the
  // counters' growth since the start of the measurement.
  const auto over = [&](double sum, double total) {
    return !(sum <= total * (1 + tol) + 1e-6 * (1 + std::abs(total)));
  };
  if (over(sum_coll, d_coll) || over(sum_dis, c.dissipated_energy - s.start.dissipated_energy) ||
      over(sum_inj, c.injected_energy - s.start.injected_energy) ||
      over(sum_vir, c.virial - s.start.virial))
    refuse(
        fmt::format("the data sets' records sum to more than the counters allow ({:.9g} "
                    "collisions of {:.9g})",
                    sum_coll, d_coll));

  // The sampler saw the same data sets: its per-set time, T and N rows are the records'. (For
  // a mixture the whole-gas sampler's T is that of the unweighted velocities, the record's the
  // mass-weighted mixture T (docs/mixtures.md): there t and N are compared.)
  const bool same_t_kind = config.species.empty();
  const auto& curves = s.sampler.curves;
  if (curves.size() >= 3) {
    if (curves[0].size() != s.sets.size())
      refuse(fmt::format("the sampler holds {} data sets, the records {}", curves[0].size(),
                         s.sets.size()));
    for (size_t k = 0; k < s.sets.size(); ++k) {
      const Thermo& r = s.sets[k];
      const auto& tr = curves[0][k];
      const auto& te = curves[1].size() > k ? curves[1][k] : tr;
      const auto& nr = curves[2].size() > k ? curves[2][k] : tr;
      if (tr.size() != 1 || te.size() != 1 || nr.size() != 1 || !(nr[0] == n) ||
          !(r.time == 0 || tr[0] == r.time) ||
          !(!same_t_kind || std::abs(te[0] - r.temperature) <= 1e-9 * r.temperature + 1e-300))
        refuse(fmt::format("the sampler's data set {} (t, T, N) is not the record's", k));
    }
  }
  for (const auto& curve : curves)
    for (const auto& row : curve)
      for (double v : row)
        if (std::isinf(v)) refuse("an infinite value in the sampler state");
  double counted = 0;
  for (double v : s.sampler.pooled_counts) {
    if (!(v >= 0 && v == std::floor(v))) refuse("a pooled speed count that is no count");
    counted += v;
  }
  if (!(s.sampler.pooled_total == n * double(s.sets.size()) && counted <= s.sampler.pooled_total))
    refuse(fmt::format("pooled speeds {} of {} (N x data sets = {})", counted,
                       s.sampler.pooled_total, n * double(s.sets.size())));
}

}  // namespace grangas
