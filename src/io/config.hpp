// io/config.hpp — the run configuration: every key of a run's TOML file.
//
// Tables mirror the TOML file one to one ([system] -> SystemConfig, ...); a module that has its
// own parameter struct owns it ([measure] is measure::MeasureParams) and Config aggregates it.
// Each key is declared once — range, default, doc line — in io/config_schema.hpp: to add a key,
// add the struct member here (or in the module's struct) and one line there.
// parse_config() reads TOML text, applies `--set table.key=value` overrides, rejects unknown
// keys and out-of-range values with InputError (one line that names the key and the allowed
// range), and resolves derived values (N <-> volume fraction <-> box length). to_toml() writes
// the fully resolved configuration, which parses back to the identical Config.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "measure/measure_params.hpp"

namespace grangas {

struct SystemConfig {
  int64_t n_particles = 4000;      // N; any two of (N, volume_fraction, box_length) fix the third
  double volume_fraction = 0.214;  // nu = N pi sigma^3 / (6 L^3), allowed (0, 0.49] (fluid branch)
  double box_length = 0;           // L in sigma; resolved from N and nu when not given
  double restitution = 0.5;        // e in [0, 1]
  // "FILE[:FRAME]": start from that frame of an H5MD or extended-XYZ file (io/
  // initial_state_file.hpp); N and the box then come from the file and may not be set.
  std::string initial;
  bool operator==(const SystemConfig&) const = default;
};

struct ForcingConfig {
  std::string kind = "white_noise";  // "white_noise" | "none"
  double temperature = 1.0;          // target T (used when strength is not given)
  std::optional<double> strength;    // F of Eq. 3 (Langevin convention: <dv_x^2> = 2 F dt)
  double kick_interval = 0.1;        // mean kick interval per particle, in mean collision times
  int64_t kicked = 0;  // N_k per kick event (even); 0 = all (parse_config resolves it to N or N-1)
  bool refine = true;  // refine F during equilibration to hit the target T
  bool operator==(const ForcingConfig&) const = default;
};

struct RunConfig {
  uint64_t seed = 1;
  double equilibration = 50;      // collisions per particle before measuring
  int64_t data_sets = 50;         // M
  double data_set_interval = 10;  // Delta t in mean collision times, >= 5 (paper, Sec. II)
  // relative T drift allowed between the halves of the last equilibration window
  double drift_tolerance = 0.02;
  int64_t replicas = 1;  // R independent replicas whose data sets are pooled (docs/sweep.md)
  // "steady" (the paper's protocol) | "cooling" (free cooling, docs/cooling.md)
  std::string protocol = "steady";
  double cooling_collisions = 100;  // cooling: collisions per particle to follow
  int64_t cooling_samples = 60;     // cooling: samples, geometric in collisions per particle
  bool operator==(const RunConfig&) const = default;
};

struct EngineConfig {
  double collapse_guard = 1e-8;  // normal speeds below this (units of sqrt(T)) collide elastically
  bool check_overlaps = false;   // all-pairs overlap check at every data set (O(N^2), for tests)
  // threads of the engine's batch work; 0 = all cores (shared by replicas run at once).
  // Results do not depend on it, so a run may resume with another value.
  int threads = 0;
  std::string collapse_model = "guard";  // "guard" | "tc" (TC model, docs/collapse.md)
  double tc_time = 1e-3;  // TC model contact duration t_c, in mean collision times
  bool operator==(const EngineConfig&) const = default;
};

// [measure] is the samplers' own struct (measure/measure_params.hpp).
using MeasureConfig = measure::MeasureParams;

struct OutputConfig {
  bool snapshots = false;           // write positions and velocities of every data set
  double checkpoint_seconds = 300;  // wall seconds between checkpoints
  double progress_seconds = 5;      // seconds between progress lines when not on a terminal
  // with snapshots: "h5md" (trajectory.h5) | "extxyz" | "lammps" | "all" (docs/formats.md)
  std::string snapshot_format = "h5md";
  bool operator==(const OutputConfig&) const = default;
};

// [dsmc]: only `grangas dsmc` reads it (docs/dsmc.md); `grangas run` ignores it.
struct DsmcConfig {
  std::string kernel = "hard_spheres";  // "hard_spheres" | "maxwell" (pseudo-Maxwell molecules)
  double time_step = 0.1;               // dt in mean collision times
  int64_t group_size = 65536;           // particles per collision group (groups run in parallel)
  int threads = 2;                      // worker threads (results do not depend on them)
  bool operator==(const DsmcConfig&) const = default;
};

// One [[species]] table of a mixture (docs/mixtures.md). Without any the gas is the paper's
// one kind of sphere (sigma = m = 1, e = system.restitution). parse_config resolves every
// species to a count (from its fraction of N), so the written file gives counts.
struct SpeciesConfig {
  std::string name;              // unique; names the species in every output
  double diameter = 1;           // sigma_s
  double mass = 1;               // m_s
  int64_t count = 0;             // N_s; 0 = from fraction (all species give one kind)
  std::optional<double> fraction;  // x_s = N_s / N (resolved into count)
  bool operator==(const SpeciesConfig&) const = default;
};

// One [[restitution_pairs]] table: e_st of one unordered pair of species (symmetric); every
// pair not listed collides with system.restitution.
struct RestitutionPair {
  std::vector<std::string> species;  // the two names (may be equal: e_ss)
  std::optional<double> restitution;  // e_st (required)
  bool operator==(const RestitutionPair&) const = default;
};

struct Config {
  SystemConfig system;
  ForcingConfig forcing;
  RunConfig run;
  EngineConfig engine;
  MeasureConfig measure;
  OutputConfig output;
  DsmcConfig dsmc;
  std::vector<SpeciesConfig> species;             // [[species]]; empty = one kind of sphere
  std::vector<RestitutionPair> restitution_pairs;  // [[restitution_pairs]]
  bool operator==(const Config&) const = default;
};

// Parses TOML text (may be empty: all defaults), then applies overrides of the
// form "table.key=value" in order. Throws InputError on any bad key or value.
Config parse_config(const std::string& toml_text, const std::vector<std::string>& overrides = {});
Config load_config_file(const std::string& path, const std::vector<std::string>& overrides = {});
// A command's config: the file at `path`, or the defaults when it is empty, with the overrides.
Config load_config(const std::string& path, const std::vector<std::string>& overrides);
// The fully resolved configuration as TOML; parse_config(to_toml(c)) == c.
std::string to_toml(const Config& c);

}  // namespace grangas
