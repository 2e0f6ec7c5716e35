// io/config_schema.hpp — every config key declared once: table, name, member, type, range, doc.
//
// The reader (config_tables.cpp), the TOML and JSON writers and the docs check
// (tests/io/test_config_docs.cpp) are all derived from these tables. To add a key: add the
// struct member (io/config.hpp or the module's parameter struct), then one line in its table
// below. The default is the struct member's initial value; `expect` completes the type error
// "table.key = v must be <expect>"; `check` gives the range and the wording of its error.
// Checks that couple keys (N / nu / L, kicked <= N, replicas <= data_sets, windows inside
// r_max) stay as code in config.cpp.
#pragma once
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "io/config.hpp"

namespace grangas::config_schema {

// Most particles a run may ask for (guards against typos that would exhaust memory).
inline constexpr int64_t kMaxParticles = 100'000'000;
// Smallest box side, in particle diameters (minimum-image convention and cell list).
inline constexpr double kMinBoxLength = 3.0;
// Range of forcing.temperature. Hard spheres have no energy scale: T only sets the time unit
// (speeds ~ T^1/2, every time ~ T^-1/2, F ~ T^3/2), so no physics bounds it, but the engine
// forms products of these with N <= 1e8, L^2 and run lengths up to 1e15 tau. Within
// [1e-100, 1e100] the most extreme of them, F ~ 1e-150 (times 1 - e^2 and nu) and 1e150,
// stay normal doubles (1e-308 to 1e308) by over 100 orders of magnitude; 1e-300 gave F = 0.
inline constexpr double kMinTemperature = 1e-100, kMaxTemperature = 1e100;
// Most [[species]] of a mixture: the engine keeps a particle's species in one byte and its
// pair tables (K x K) in L1 (engine/species.hpp, kMaxSpecies; run/plan checks they agree).
inline constexpr int64_t kMaxSpecies = 64;
// Largest sigma_max / sigma_min: the engine's cells are sigma_max wide and a small sphere's
// prediction scans 27 of them, ~27 nu (sigma_max/sigma_min)^3 partners (engine/species.hpp,
// kMaxSizeRatio).
inline constexpr double kMaxSizeRatio = 10.0;

// A single-key range and the wording of its one-line error (`v` is the value read):
//   kInterval "K = v is outside the allowed range [lo, hi]<note>"   ('(' / ')' when open)
//   kAtLeast  "K = v must be a finite number >= lo<note>"  ('>' when lo_open; "an integer" for
//             integer keys), and "K = v is above the maximum <max><max_note>" above `max`
//   kMinimum  "K = v is below the minimum lo<note>"
//   kOneOf    "K = \"v\" is not one of: <note>"                   (strings; note = "a, b")
//   kVolumeFraction  check_volume_fraction (io/config_checks.hpp)
struct Check {
  enum class Kind { kNone, kInterval, kAtLeast, kMinimum, kOneOf, kVolumeFraction };
  Kind kind = Kind::kNone;
  double lo = 0, hi = 0;
  bool lo_open = false, hi_open = false;
  std::string_view note;
  double max = std::numeric_limits<double>::infinity();
  std::string_view max_note;
};

// Builders (assignments rather than braces: GCC warns about members left to their defaults).
constexpr Check make(Check::Kind kind, double lo, double hi, bool lo_open, std::string_view note) {
  Check c;
  c.kind = kind;
  c.lo = lo;
  c.hi = hi;
  c.lo_open = lo_open;
  c.note = note;
  return c;
}
constexpr Check any() {
  return {};
}
constexpr Check closed(double lo, double hi, std::string_view note = {}) {
  return make(Check::Kind::kInterval, lo, hi, false, note);
}
constexpr Check left_open(double lo, double hi, std::string_view note = {}) {
  return make(Check::Kind::kInterval, lo, hi, true, note);
}
constexpr Check at_least(double lo, std::string_view note = {}) {
  return make(Check::Kind::kAtLeast, lo, 0, false, note);
}
constexpr Check above(double lo, std::string_view note = {}) {
  return make(Check::Kind::kAtLeast, lo, 0, true, note);
}
constexpr Check minimum(double lo, std::string_view note) {
  return make(Check::Kind::kMinimum, lo, 0, false, note);
}
constexpr Check one_of(std::string_view choices) {
  return make(Check::Kind::kOneOf, 0, 0, false, choices);
}
constexpr Check volume_fraction() {
  return make(Check::Kind::kVolumeFraction, 0, 0, false, {});
}
constexpr Check with_max(Check c, double max, std::string_view max_note) {
  c.max = max;
  c.max_note = max_note;
  return c;
}

template <class S>
using Member = std::variant<double S::*, std::optional<double> S::*, int64_t S::*, uint64_t S::*,
                            int S::*, bool S::*, std::string S::*, std::vector<double> S::*,
                            std::vector<std::string> S::*>;

template <class S>
struct Key {
  std::string_view name;
  Member<S> member;
  std::string_view expect;  // "a number in [0, 1]": the type error's "must be ..."
  Check check;
  std::string_view doc;  // one line: the comment beside the key in the written TOML file
  // docs/config.md's default when the struct's value is only a placeholder ("from N and ν")
  std::string_view default_doc = {};
};

template <class S>
struct Table {
  std::string_view name;
  S Config::*member;
  std::span<const Key<S>> keys;
};

// An array of tables ([[species]]): every element is read by the same keys.
template <class S>
struct ArrayTable {
  std::string_view name;
  std::vector<S> Config::*member;
  std::span<const Key<S>> keys;
};

// clang-format off
inline const Key<SystemConfig> kSystemKeys[] = {
  {"n_particles", &SystemConfig::n_particles, "an integer >= 2",
   with_max(at_least(2), kMaxParticles, " (memory guard)"), "N"},
  {"volume_fraction", &SystemConfig::volume_fraction, "a number in (0, 0.49]", volume_fraction(),
   "nu = N pi / (6 L^3)"},
  {"box_length", &SystemConfig::box_length, "a number >= 3 (particle diameters)",
   minimum(kMinBoxLength, " particle diameters (minimum-image convention and cell list)"),
   "L in particle diameters", "from N and ν"},
  {"restitution", &SystemConfig::restitution, "a number in [0, 1]", closed(0, 1), "e"},
  // Read and checked in config.cpp (io/initial_state_file.hpp): N and the box then come from it.
  {"initial", &SystemConfig::initial, "a file name \"FILE[:FRAME]\" (H5MD or extended XYZ)",
   any(), "\"\": lattice start; or FILE[:FRAME] (docs/cooling.md)"},
};

inline const Key<ForcingConfig> kForcingKeys[] = {
  {"kind", &ForcingConfig::kind, "one of: white_noise, none", one_of("white_noise, none"),
   "white_noise | none"},
  {"temperature", &ForcingConfig::temperature, "a number in [1e-100, 1e100]",
   closed(kMinTemperature, kMaxTemperature,
          " (T only sets the time unit; outside it F or the times leave the double range)"),
   "target T"},
  {"strength", &ForcingConfig::strength, "a number >= 0", at_least(0),
   "F of Eq. 3 (temperature not used for F)"},
  // The paper found the velocity distribution unchanged only for dt < 1/(5 nu_coll) (Sec. II).
  {"kick_interval", &ForcingConfig::kick_interval, "a number in (0, 0.2]",
   left_open(0, 0.2, " (mean collision times; the paper found the velocity distribution "
                     "unchanged only for a mean kick interval below 1/(5 nu_coll), Sec. II)"),
   "mean collision times per particle"},
  {"kicked", &ForcingConfig::kicked, "0 (all) or an even integer in [2, N]", any(),
   "N_k per kick event"},  // range needs N: config.cpp
  {"refine", &ForcingConfig::refine, "true or false", any(), "refine F during equilibration"},
};

inline const Key<RunConfig> kRunKeys[] = {
  {"seed", &RunConfig::seed, "an integer >= 0", at_least(0), "Philox key"},
  {"equilibration", &RunConfig::equilibration, "a number >= 0 (collisions per particle)",
   at_least(0), "collisions per particle"},
  {"data_sets", &RunConfig::data_sets, "an integer >= 2",
   at_least(2, " (error bars are standard deviations over the data sets)"), "M"},
  {"data_set_interval", &RunConfig::data_set_interval, "a number >= 5 (mean collision times)",
   minimum(5, " mean collision times (the paper's criterion for uncorrelated data sets, "
              "Sec. II)"),
   "mean collision times"},
  {"drift_tolerance", &RunConfig::drift_tolerance, "a number in (0, 1]", left_open(0, 1),
   "relative T drift"},
  {"replicas", &RunConfig::replicas, "an integer in [1, run.data_sets]", any(),
   "independent replicas, data sets pooled"},  // range needs data_sets: config.cpp
  // Free cooling (docs/cooling.md); its coupled checks (forcing none, e < 1, R = 1 with system.initial): config.cpp.
  {"protocol", &RunConfig::protocol, "one of: steady, cooling", one_of("steady, cooling"),
   "steady | cooling"},
  {"cooling_collisions", &RunConfig::cooling_collisions,
   "a number in [1, 1e6] (collisions per particle)", closed(1, 1e6),
   "cooling: collisions per particle"},
  {"cooling_samples", &RunConfig::cooling_samples, "an integer in [2, 100000]",
   closed(2, 100000, " (integer)"), "cooling: samples, geometric in collisions"},
};

inline const Key<EngineConfig> kEngineKeys[] = {
  {"collapse_guard", &EngineConfig::collapse_guard, "a number in [0, 0.01]", closed(0, 0.01),
   "units of sqrt(T)"},
  {"check_overlaps", &EngineConfig::check_overlaps, "true or false", any(),
   "O(N^2) check per data set"},
  {"threads", &EngineConfig::threads, "an integer in [0, 256] (0 = all cores)",
   closed(0, 256, " (integer)"), "batch threads, 0 = all cores"},
  {"collapse_model", &EngineConfig::collapse_model, "one of: guard, tc", one_of("guard, tc"),
   "guard | tc (docs/collapse.md)"},
  // t_c must stay far below the mean free time, or the gas stops dissipating.
  {"tc_time", &EngineConfig::tc_time, "a number in [1e-9, 0.1] (mean collision times)",
   closed(1e-9, 0.1), "TC contact time, mean collision times"},
};

using measure::MeasureParams;
inline const Key<MeasureParams> kMeasureKeys[] = {
  {"speed_bin", &MeasureParams::speed_bin, "a number in [0.001, 1]", closed(0.001, 1), "delta c"},
  {"speed_max", &MeasureParams::speed_max, "a number in [1, 50]", closed(1, 50),
   "c range of f(c)"},
  {"sonine_order", &MeasureParams::sonine_order, "an integer in [2, 12]",
   closed(2, 12, " (integer)"), "K"},
  {"tail_window", &MeasureParams::tail_window, "a pair [lo, hi] of numbers", any(),
   "c range of the tail fit"},  // inside [0, speed_max]: config.cpp
  {"shell_width", &MeasureParams::shell_width, "a number in [0.001, 0.5] (particle diameters)",
   closed(0.001, 0.5), "delta r"},
  {"r_max", &MeasureParams::r_max, "0 (auto) or a number in (1, L/2]", at_least(0),
   "largest r of g(r)"},  // upper bound needs L: config.cpp
  {"power_law_window", &MeasureParams::power_law_window, "a pair [lo, hi] of numbers", any(),
   "r range of the power-law fit"},  // inside [1, r_max]: config.cpp
  {"correlations", &MeasureParams::correlations, "true or false", any(), "velocity correlations"},
  {"exact_range", &MeasureParams::exact_range, "a number >= 1 (particle diameters)",
   at_least(1, " (particle diameters)"), "r below which pairs are summed exactly"},
  // The FFT grid has (L / fft_spacing)^3 points: the lower bound keeps it in memory.
  {"fft_spacing", &MeasureParams::fft_spacing, "a number in [0.05, 1] (particle diameters)",
   closed(0.05, 1), "largest FFT grid spacing"},
  {"threads", &MeasureParams::threads, "an integer in [1, 256]", closed(1, 256, " (integer)"),
   "threads of the correlation pass"},
};

inline const Key<OutputConfig> kOutputKeys[] = {
  {"snapshots", &OutputConfig::snapshots, "true or false", any(),
   "positions and velocities per data set"},
  {"checkpoint_seconds", &OutputConfig::checkpoint_seconds, "a number > 0", above(0),
   "wall seconds"},
  {"progress_seconds", &OutputConfig::progress_seconds, "a number > 0", above(0),
   "when not on a terminal"},
  {"snapshot_format", &OutputConfig::snapshot_format, "one of: h5md, extxyz, lammps, all",
   one_of("h5md, extxyz, lammps, all"), "h5md | extxyz | lammps | all"},
};

inline const Key<DsmcConfig> kDsmcKeys[] = {
  {"kernel", &DsmcConfig::kernel, "one of: hard_spheres, maxwell",
   one_of("hard_spheres, maxwell"), "hard_spheres | maxwell (grangas dsmc only)"},
  {"time_step", &DsmcConfig::time_step, "a number in (0, 1] (mean collision times)",
   left_open(0, 1, " (mean collision times)"), "mean collision times"},
  {"group_size", &DsmcConfig::group_size, "an integer >= 2", at_least(2),
   "particles per collision group"},
  {"threads", &DsmcConfig::threads, "an integer in [1, 256]", closed(1, 256, " (integer)"),
   "worker threads"},
};

// A mixture (docs/mixtures.md). Names, counts against N, fractions summing to 1, the size
// ratio and the pairs' names are coupled checks: io/config_species.cpp.
inline const Key<SpeciesConfig> kSpeciesKeys[] = {
  {"name", &SpeciesConfig::name, "a name of letters, digits, '_' or '-'", any(),
   "unique name of the species", "required"},
  {"diameter", &SpeciesConfig::diameter, "a number > 0", above(0), "sigma_s"},
  {"mass", &SpeciesConfig::mass, "a number > 0", above(0), "m_s"},
  {"count", &SpeciesConfig::count, "an integer >= 1", at_least(1), "N_s (or fraction)",
   "from fraction"},
  {"fraction", &SpeciesConfig::fraction, "a number in (0, 1]", left_open(0, 1),
   "x_s = N_s / N (or count)"},
};

inline const Key<RestitutionPair> kRestitutionPairKeys[] = {
  {"species", &RestitutionPair::species, "a pair [\"A\", \"B\"] of species names", any(),
   "the two species", "required"},
  {"restitution", &RestitutionPair::restitution, "a number in [0, 1]", closed(0, 1), "e_st",
   "required"},
};
// clang-format on

// Calls f(ArrayTable<S>) for every array of tables, in file order (after the tables).
template <class F>
void for_each_array_table(F&& f) {
  f(ArrayTable<SpeciesConfig>{"species", &Config::species, kSpeciesKeys});
  f(ArrayTable<RestitutionPair>{"restitution_pairs", &Config::restitution_pairs,
                                kRestitutionPairKeys});
}

// Calls f(Table<S>) for every table, in file order.
template <class F>
void for_each_table(F&& f) {
  f(Table<SystemConfig>{"system", &Config::system, kSystemKeys});
  f(Table<ForcingConfig>{"forcing", &Config::forcing, kForcingKeys});
  f(Table<RunConfig>{"run", &Config::run, kRunKeys});
  f(Table<EngineConfig>{"engine", &Config::engine, kEngineKeys});
  f(Table<MeasureParams>{"measure", &Config::measure, kMeasureKeys});
  f(Table<OutputConfig>{"output", &Config::output, kOutputKeys});
  f(Table<DsmcConfig>{"dsmc", &Config::dsmc, kDsmcKeys});
}

// One key as text, for docs, help and bindings (derived from the tables above).
struct KeyInfo {
  std::string table, name;
  std::string default_text;  // TOML text of the default, or the key's default_doc
  std::string expect, doc;
};
std::vector<KeyInfo> key_infos();
std::vector<std::string> table_names();
std::vector<std::string> array_table_names();  // [[species]], [[restitution_pairs]]

// TOML text of a value: shortest round-trip doubles with ".0", quoted strings, [a, b] pairs.
std::string toml_text(double v);
std::string toml_text(int64_t v);
std::string toml_text(uint64_t v);
std::string toml_text(int v);
std::string toml_text(bool v);
std::string toml_text(const std::string& v);
std::string toml_text(const std::vector<double>& v);
std::string toml_text(const std::vector<std::string>& v);

}  // namespace grangas::config_schema
