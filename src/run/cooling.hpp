// run/cooling.hpp — the free-cooling protocol (run.protocol = "cooling", docs/cooling.md): no
// forcing, e < 1, from system.initial or from the lattice after run.equilibration collisions per
// particle of elastic dynamics; samples at instants geometric in collisions per particle (their
// times predicted by Haff's law), compared with Haff's law, the HCS a2 and the shear-mode
// stability of theory/hcs.hpp. Writes config.toml, run.log, cooling.json and final.h5.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "io/config.hpp"
#include "measure/cooling_observables.hpp"
#include "run/run.hpp"

namespace grangas {

struct CoolingPoint {
  double time = 0;                 // since the start of cooling
  double collisions = 0;           // per particle since then, 2 N_coll / N
  double collision_frequency = 0;  // per particle, over the interval ending here
  double mean_temperature = 0;     // time average of T over that interval (KE integral)
  double haff_temperature = 0;     // Haff's law T0 / (1 + t / t0)^2 at this time
  uint64_t guarded = 0;            // collisions made elastic by the collapse guard so far
  measure::CoolingObservables obs;
};

struct CoolingAnalysis {
  double t0_temperature = 0, a2_start = 0;
  // First sample where |T / T_Haff - 1| > haff_tolerance, and where the shear-mode temperature
  // exceeds shear_factor T_Haff; time < 0: never (the whole run followed Haff's law).
  double haff_tolerance = 0.1, shear_factor = 4.0;
  double haff_departure_time = -1, haff_departure_collisions = -1;
  double shear_departure_time = -1, shear_departure_collisions = -1;
  double decades_followed = 0;  // log10(T0 / T) at the last sample before the departure
  // a2 and a3 over the samples with collisions >= scaling_from (the scaling state), mean and
  // standard error of the mean.
  double scaling_from = 5;
  double a2_mean = 0, a2_error = 0, a3_mean = 0, a3_error = 0;
  int scaling_samples = 0;
};

// The sample instants in collisions per particle: 0, then `samples` - 1 values geometric from
// min(0.1, total / 100) to `total`.
std::vector<double> cooling_schedule(double total, int64_t samples);

CoolingAnalysis analyse_cooling(const std::vector<CoolingPoint>& pts);

// The cooling.json text: configuration, theory (theory/hcs.hpp), series and analysis.
std::string cooling_json(const Config& config, const std::vector<CoolingPoint>& pts,
                         const CoolingAnalysis& an, const std::string& failure);

// Runs the protocol in options.out_dir. Returns 0, 3 (collapse; the samples so far are
// written) or 128 + signal (stopped; the samples so far are written, no resume: run again).
int run_cooling(const Config& config, const RunOptions& options);

}  // namespace grangas
