// dsmc/simulate.hpp — one DSMC run in memory: plan, Maxwellian start at the target T,
// equilibration, M data sets measured by the same samplers as the MD (f(c), g(c), a_k by Eq. 20
// and 21, tail fit), and the summary JSON with the same measurement keys as `grangas run`.
// dsmc/run_dsmc.hpp writes it to files; tests and the bench call it directly.
#pragma once
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dsmc/plan.hpp"
#include "io/config.hpp"
#include "measure/sampler.hpp"

namespace grangas::dsmc {

// What one data-set interval measured (cf. run/thermo.hpp of the MD).
struct SetRecord {
  double temperature = 0;                         // Eq. 6 at the data-set time
  double mean_temperature = 0;                    // time average over the interval
  double collision_frequency = 0;                 // collisions per particle per unit time
  double injected_rate = 0, dissipated_rate = 0;  // energy per particle per unit time
  double momentum = 0;                            // |total momentum|
  // Mixtures: T_s and a2_s of each species at the data-set time (dsmc/mixture.hpp).
  std::vector<double> species_temperature, species_a2;
};

struct DsmcResult {
  DsmcPlan plan;
  measure::Sampler sampler;
  std::vector<SetRecord> sets;
  SolverStats stats;  // over the measured data sets only
  double equilibrated_temperature = 0;
  double wall_seconds = 0, equilibration_seconds = 0;
  uint32_t groups = 1;
  nlohmann::json summary;
};

struct Callbacks {
  std::function<void(const std::string&)> log;                                  // may be empty
  std::function<void(double done, double total, const std::string&)> progress;  // may be empty
};

// Runs the DSMC described by `config` (its [system], [forcing], [run], [measure] and [dsmc]
// tables; [engine] and forcing.kick_interval / kicked / refine do not apply). Throws InputError
// for a configuration DSMC cannot run. A configuration with [[species]] runs as a mixture.
DsmcResult simulate_dsmc(const Config& config, const Callbacks& callbacks = {});
// The same for an explicit mixture (an empty one: the one-species gas, whatever the config). Its
// data sets record T_s and a2_s; the Sampler's one-species measurements (f(c), a_k of the whole
// gas) are not taken.
DsmcResult simulate_dsmc_mixture(const Config& config, const DsmcMixture& mixture,
                                 const Callbacks& callbacks = {});

// summary.json of a finished simulation (also stored in DsmcResult::summary).
nlohmann::json dsmc_summary(const Config& config, const DsmcResult& r);
// A few lines for the terminal.
std::string dsmc_summary_text(const nlohmann::json& summary);

}  // namespace grangas::dsmc
