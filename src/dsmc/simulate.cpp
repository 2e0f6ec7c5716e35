// dsmc/simulate.cpp — the DSMC run protocol: Maxwellian start at the target T, equilibration for
// run.equilibration mean collision times, then run.data_sets data sets every
// run.data_set_interval mean collision times, each passed to the measurement Sampler.
#include "dsmc/simulate.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "core/errors.hpp"
#include "core/wall_clock.hpp"
#include "dsmc/mixture.hpp"
#include "engine/initial_state.hpp"
#include "io/protocol.hpp"

namespace grangas::dsmc {

namespace {

// The MD's measurement settings without the velocity correlations (there are no positions).
MeasureConfig velocity_only(const MeasureConfig& m) {
  MeasureConfig out = m;
  out.correlations = false;
  return out;
}

}  // namespace

DsmcResult simulate_dsmc(const Config& config, const Callbacks& cb) {
  return simulate_dsmc_mixture(config, mixture_of(config), cb);
}

DsmcResult simulate_dsmc_mixture(const Config& config, const DsmcMixture& mixture,
                                 const Callbacks& cb) {
  const auto wall0 = std::chrono::steady_clock::now();
  auto log = [&](const std::string& s) {
    if (cb.log) cb.log(s);
  };
  const DsmcPlan plan = make_dsmc_plan(config, mixture);
  const bool mix = !plan.mixture.empty();
  if (plan.n > 0xFFFFFFF0u) throw InputError("system.n_particles is too large for the DSMC");
  const uint32_t data_sets = uint32_t(config.run.data_sets);
  const double total_steps = double(plan.equilibration_steps + data_sets * plan.steps_per_set);
  auto progress = [&](double done, const std::string& s) {
    if (cb.progress) cb.progress(done, total_steps, s);
  };

  std::vector<uint8_t> labels = mix ? species_labels(plan.mixture.counts) : std::vector<uint8_t>{};
  const std::vector<double> masses = particle_masses(labels, plan.mixture.species);
  std::vector<double> species_mass;
  for (const auto& sp : plan.mixture.species) species_mass.push_back(sp.mass);
  Solver solver(solver_params(plan, config),
                mix ? maxwellian_velocities(plan.n, plan.temperature, config.run.seed, masses)
                    : maxwellian_velocities(plan.n, plan.temperature, config.run.seed),
                std::move(labels));
  log(fmt::format(
      "grangas dsmc: kernel {}, N = {}, nu = {:.6g} (n = {:.6g}, chi = {:.6g}), e = {}, "
      "seed = {}",
      kernel_name(plan.kernel), plan.n, plan.volume_fraction, plan.number_density, plan.chi,
      plan.restitution, config.run.seed));
  log(
      fmt::format("time unit tau = {:.6g} (1/omega at T = {:.6g}); dt = {:.6g} tau; F = {:.6g}; "
                  "{} collision groups",
                  plan.collision_time, plan.temperature, config.dsmc.time_step, plan.strength,
                  solver.groups()));
  if (!plan.note.empty()) log("note: " + plan.note);

  // run.protocol = "cooling": no noise, velocities rescaled to the start T after every step,
  // so the run converges to the scaling state of the HCS (docs/cooling.md).
  const bool scaled = protocol_of(config) == Protocol::Cooling;
  auto advance = [&](uint64_t k) {
    if (!scaled) return solver.advance(k);
    for (uint64_t s = 0; s < k; ++s) {
      solver.advance(1);
      solver.rescale(std::sqrt(plan.temperature / solver.temperature()));
    }
  };
  if (scaled) log("cooling protocol: scaled variables, T rescaled to the start value every step");
  // Equilibration in chunks of one data-set interval (for the progress line).
  for (uint64_t done = 0; done < plan.equilibration_steps;) {
    const uint64_t k = std::min(plan.steps_per_set, plan.equilibration_steps - done);
    advance(k);
    done += k;
    progress(double(done), fmt::format("equilibrating, T = {:.4f}", solver.temperature()));
  }
  const double eq_seconds = seconds_since(wall0);
  const double t_eq = solver.temperature();
  log(fmt::format("equilibrated for {:.6g} tau: T = {:.6g} (target {:.6g})",
                  plan.equilibration_steps * config.dsmc.time_step, t_eq, plan.temperature));

  DsmcResult r{plan,       measure::Sampler(velocity_only(config.measure), plan.box_length),
               {},         {},
               t_eq,       0,
               eq_seconds, solver.groups(),
               {}};
  const SolverStats start = solver.stats();
  for (uint32_t k = 0; k < data_sets; ++k) {
    const SolverStats a = solver.stats();
    advance(plan.steps_per_set);
    const SolverStats& b = solver.stats();
    const double dt = plan.data_set_interval, n = plan.n;
    SetRecord s;
    s.temperature = solver.temperature();
    s.mean_temperature = 2.0 * (b.ke_integral - a.ke_integral) / (3.0 * n * dt);
    s.collision_frequency = 2.0 * double(b.collisions - a.collisions) / (n * dt);
    s.injected_rate = (b.injected_energy - a.injected_energy) / (n * dt);
    s.dissipated_rate = (b.dissipated_energy - a.dissipated_energy) / (n * dt);
    s.momentum = norm(solver.momentum());
    if (mix) {
      const SpeciesMoments sm =
          species_moments(solver.velocities(), solver.species(), species_mass);
      s.species_temperature = sm.temperature;
      s.species_a2 = sm.a2;
    } else {
      r.sampler.add(solver.snapshot(plan.box_length));
    }
    r.sets.push_back(s);
    progress(double(plan.equilibration_steps + (k + 1) * plan.steps_per_set),
             fmt::format("T = {:.4f}", s.temperature));
  }
  const SolverStats& end = solver.stats();
  r.stats.steps = end.steps - start.steps;
  r.stats.candidates = end.candidates - start.candidates;
  r.stats.collisions = end.collisions - start.collisions;
  r.stats.majorant_raises = end.majorant_raises - start.majorant_raises;
  r.stats.injected_energy = end.injected_energy - start.injected_energy;
  r.stats.dissipated_energy = end.dissipated_energy - start.dissipated_energy;
  r.stats.ke_integral = end.ke_integral - start.ke_integral;
  r.wall_seconds = seconds_since(wall0);
  r.summary = dsmc_summary(config, r);
  return r;
}

}  // namespace grangas::dsmc
