// tests/dsmc/dsmc_mixture_runs.hpp — helpers of the mixture DSMC tests: a binary mixture and
// one DSMC run of it through the plan (simulate_dsmc), free cooling or heated.
#pragma once
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "dsmc/mixture.hpp"
#include "dsmc/simulate.hpp"
#include "io/config.hpp"

namespace grangas::dsmc::testing {

// Species A (d1, m1) and B (d2, m2) with n1 and n2 grains, e for every pair.
inline DsmcMixture binary(double d1, double m1, double d2, double m2, double e, uint32_t n1,
                          uint32_t n2) {
  DsmcMixture mx;
  mx.names = {"A", "B"};
  const double n = double(n1) + n2;
  mx.species = {{d1, m1, n1 / n}, {d2, m2, n2 / n}};
  mx.counts = {n1, n2};
  mx.restitution = {e, e, e, e};
  return mx;
}

// x = 1/2, equal sizes, masses 1 and mass_ratio, nu = 0.01: free cooling in scaled variables
// (run.protocol = "cooling") or heated by white noise at T = 1; 40 tau of equilibration, then
// `sets` data sets 5 tau apart, time step dt (in tau).
inline nlohmann::json run_binary(double e, double mass_ratio, bool heated, uint32_t n, int sets,
                                 uint64_t seed, double nu = 0.01,
                                 double dt = 0.05) {
  const Config c = parse_config(
      "", {"system.restitution=" + std::to_string(e), "system.n_particles=" + std::to_string(n),
           "system.volume_fraction=" + std::to_string(nu),
           "dsmc.time_step=" + std::to_string(dt), "dsmc.threads=2",
           "run.seed=" + std::to_string(seed), "run.equilibration=40",
           "run.data_sets=" + std::to_string(sets), "run.data_set_interval=5",
           heated ? "forcing.kind=\"white_noise\"" : "forcing.kind=\"none\"",
           heated ? "run.protocol=\"steady\"" : "run.protocol=\"cooling\""});
  return simulate_dsmc_mixture(c, binary(1.0, 1.0, 1.0, mass_ratio, e, n / 2, n - n / 2)).summary;
}

}  // namespace grangas::dsmc::testing
