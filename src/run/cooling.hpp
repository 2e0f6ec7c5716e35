// run/cooling.hpp — the free-cooling protocol (run.protocol = "cooling", docs/cooling.md): no
// forcing, e < 1, from system.initial or from the lattice after run.equilibration collisions per
// particle of elastic dynamics; samples at instants geometric in collisions per particle (their
// times predicted by Haff's law), compared with Haff's law, the HCS a2 and the shear-mode
// stability of theory/hcs.hpp. Run by the one run driver (run/run.hpp) as the protocol of
// run/cooling_protocol.cpp: writes config.toml, run.log, cooling.json, summary.json, final.h5.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "io/config.hpp"
#include "measure/cooling_observables.hpp"

namespace grangas {

struct CoolingPoint {
  double time = 0;                 // since the start of cooling
  double collisions = 0;           // per particle since then, 2 N_coll / N
  double collision_frequency = 0;  // per particle, over the interval ending here
  double mean_temperature = 0;     // time average of T over that interval (KE integral)
  double haff_temperature = 0;     // Haff's law T0 / (1 + t / t0)^2 at this time
  uint64_t guarded = 0;            // collisions made elastic by the collapse guard so far
  // The engine's cumulative counters at this sample (the next interval's differences).
  uint64_t total_collisions = 0;
  double ke_integral = 0;
  measure::CoolingObservables obs;
};

struct CoolingAnalysis {
  double t0_temperature = 0, a2_start = 0;
  // First sample where |T / T_Haff - 1| > haff_tolerance, and where the shear-mode temperature
  // exceeds shear_factor x shear_level x T_Haff; time < 0: never (the whole run followed
  // Haff's law). shear_level is the stationary T_shear / T of the stable HCS (fluctuating
  // hydrodynamics: 1 / (1 - (k_c / k_min)^2) below L_c, docs/cooling.md), 1 above L_c.
  double haff_tolerance = 0.1, shear_factor = 4.0, shear_level = 1.0;
  double haff_departure_time = -1, haff_departure_collisions = -1;
  double shear_departure_time = -1, shear_departure_collisions = -1;
  double decades_followed = 0;  // log10(T0 / T) at the last sample before the departure
  // a2 and a3 over the samples with collisions >= scaling_from (the scaling state), mean and
  // standard error of the mean by blocking (measure/blocking.hpp; tau_int in samples, and
  // whether the blocking reached a plateau — with ~25 samples it often does not).
  double scaling_from = 5;
  double a2_mean = 0, a2_error = 0, a3_mean = 0, a3_error = 0, a2_tau_int = 0.5;
  bool errors_converged = false;
  int scaling_samples = 0;
  // The shear mode against linear stability (theory/hcs.hpp): d ln(T_shear / T) / dc, the
  // theory's (zeta - 2 eta k_min^2 / n) / omega, and the measured least-squares slope with its
  // standard error over the growth window: c >= growth_from, before the Haff departure, and
  // T_shear < 0.1 N T (the mode's flow energy still small: the linear regime). The predicted
  // departure is ln(shear_factor / (T_shear / T at c = 0)) / growth (unstable boxes only).
  double growth_from = 1;
  double shear_growth_theory = 0, shear_growth = 0, shear_growth_error = 0;
  int shear_growth_samples = 0;
  double shear_departure_predicted_collisions = -1;
};

// The sample instants in collisions per particle: 0, then `samples` - 1 values geometric from
// min(0.1, total / 100) to `total`.
std::vector<double> cooling_schedule(double total, int64_t samples);

// The theory's growth per collision per particle of T_shear / T at k_min = 2 pi / L, and the
// stationary level of T_shear / T (1 / (1 - (k_c / k_min)^2) below L_c, 1 above).
double shear_growth_per_collision(const Config& config);
double shear_stationary_level(const Config& config);

// The analysis of a series of `config`'s run (growth and level from the functions above;
// N bounds the linear regime of the growth window).
CoolingAnalysis analyse_cooling(const std::vector<CoolingPoint>& pts, const Config& config);

// A run of R > 1 replicas (each from its own lattice start, replica_seed): the ensemble
// cooling.json of the run directory. Sample k is averaged over the replicas that reached it
// (all of them, but after a collapse); every series is the mean with its standard error over
// the replicas (`NAME_error`), the analysis is that of the mean series.
std::string cooling_ensemble_json(const Config& config,
                                  const std::vector<std::vector<CoolingPoint>>& reps,
                                  const std::string& failure);

// The cooling.json text: configuration, theory (theory/hcs.hpp), series and analysis.
std::string cooling_json(const Config& config, const std::vector<CoolingPoint>& pts,
                         const CoolingAnalysis& an, const std::string& failure);

// The run.log line of a written cooling.json: how long the run followed Haff's law, whether and
// when the shear mode left it (with the linear-stability prediction), the scaling a2.
std::string cooling_report_line(const std::filesystem::path& cooling_json_file);

}  // namespace grangas
