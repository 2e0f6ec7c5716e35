// io/config_species.cpp — coupled checks of [[species]] and [[restitution_pairs]], and the
// resolution of fractions into counts (docs/mixtures.md).
#include "io/config_species.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numeric>

#include "core/errors.hpp"
#include "io/config_checks.hpp"
#include "io/config_schema.hpp"
#include "io/error_text.hpp"

namespace grangas {

namespace {

using config_schema::kMaxSizeRatio;
using config_schema::kMaxSpecies;
using config_schema::kMinBoxLength;

// Names label HDF5 groups, XYZ species columns and summary.json keys: a plain word.
bool valid_name(const std::string& s) {
  if (s.empty() || s.size() > 32) return false;
  return std::all_of(s.begin(), s.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
  });
}

std::optional<size_t> index_of(const std::vector<SpeciesConfig>& sp, const std::string& name) {
  for (size_t i = 0; i < sp.size(); ++i)
    if (sp[i].name == name) return i;
  return std::nullopt;
}

// N_s = x_s N by largest remainders (ties to the lower index): the counts sum to N exactly.
void apportion(std::vector<SpeciesConfig>& sp, int64_t n) {
  std::vector<double> rest(sp.size());
  int64_t total = 0;
  for (size_t i = 0; i < sp.size(); ++i) {
    const double exact = *sp[i].fraction * static_cast<double>(n);
    sp[i].count = static_cast<int64_t>(std::floor(exact));
    rest[i] = exact - static_cast<double>(sp[i].count);
    total += sp[i].count;
  }
  std::vector<size_t> order(sp.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return rest[a] > rest[b]; });
  for (size_t k = 0; total < n; ++k, ++total) ++sp[order[k % order.size()]].count;
  for (size_t i = 0; i < sp.size(); ++i) {
    if (sp[i].count < 1)
      throw InputError(fmt::format(
          "species[{}].fraction = {} gives no particle of system.n_particles = {}: must be >= 1/N",
          i, format_number(*sp[i].fraction), n));
    sp[i].fraction.reset();
  }
}

double sigma3_of_counts(const std::vector<SpeciesConfig>& sp) {
  double sum = 0;
  int64_t n = 0;
  for (const auto& s : sp) {
    sum += static_cast<double>(s.count) * s.diameter * s.diameter * s.diameter;
    n += s.count;
  }
  return sum / static_cast<double>(n);
}

void check_names(const std::vector<SpeciesConfig>& sp) {
  if (static_cast<int64_t>(sp.size()) > kMaxSpecies)
    throw InputError(
        fmt::format("[[species]] has {} tables: at most {} (the engine keeps a "
                    "particle's species in one byte and its pair tables in L1)",
                    sp.size(), kMaxSpecies));
  for (size_t i = 0; i < sp.size(); ++i) {
    if (!valid_name(sp[i].name))
      throw InputError(fmt::format(
          "species[{}].name = \"{}\" must be 1 to 32 letters, digits, '_' or '-' (it names "
          "the species in every output)",
          i, quote_value(sp[i].name)));
    for (size_t j = 0; j < i; ++j)
      if (sp[j].name == sp[i].name)
        throw InputError(
            fmt::format("species[{}].name = \"{}\" repeats species[{}].name: names "
                        "must be unique",
                        i, quote_value(sp[i].name), j));
  }
}

void check_size_ratio(const std::vector<SpeciesConfig>& sp) {
  size_t lo = 0, hi = 0;
  for (size_t i = 0; i < sp.size(); ++i) {
    if (sp[i].diameter < sp[lo].diameter) lo = i;
    if (sp[i].diameter > sp[hi].diameter) hi = i;
  }
  if (!(sp[hi].diameter <= kMaxSizeRatio * sp[lo].diameter))
    throw InputError(fmt::format(
        "species[{}].diameter = {} and species[{}].diameter = {}: the size ratio {:.6g} is "
        "above the maximum {} (the engine's cells are as wide as the largest sphere and a "
        "small sphere's prediction scans 27 of them: the work per event grows as the ratio "
        "cubed)",
        hi, format_number(sp[hi].diameter), lo, format_number(sp[lo].diameter),
        sp[hi].diameter / sp[lo].diameter, format_number(kMaxSizeRatio)));
}

void check_pairs(const Config& c) {
  const auto& pairs = c.restitution_pairs;
  if (!pairs.empty() && c.species.empty())
    throw InputError(
        "restitution_pairs[0] needs [[species]] tables (without them system.restitution is "
        "the one restitution)");
  for (size_t i = 0; i < pairs.size(); ++i) {
    const std::string key = fmt::format("restitution_pairs[{}]", i);
    if (pairs[i].species.size() != 2)
      throw InputError(
          fmt::format("{}.species is required: a pair [\"A\", \"B\"] of species names", key));
    if (!pairs[i].restitution)
      throw InputError(fmt::format("{}.restitution is required: a number in [0, 1]", key));
    for (const std::string& name : pairs[i].species)
      if (!index_of(c.species, name))
        throw InputError(fmt::format("{}.species names \"{}\", which is not a [[species]] name",
                                     key, quote_value(name)));
    for (size_t j = 0; j < i; ++j) {
      const auto& a = pairs[i].species;
      const auto& b = pairs[j].species;
      const bool same = (a[0] == b[0] && a[1] == b[1]) || (a[0] == b[1] && a[1] == b[0]);
      if (same && pairs[i].restitution != pairs[j].restitution)
        throw InputError(fmt::format(
            "{}.restitution = {} gives the pair [\"{}\", \"{}\"] a second value (restitution_"
            "pairs[{}].restitution = {}): e_st is symmetric, give each pair once",
            key, format_number(*pairs[i].restitution), quote_value(a[0]), quote_value(a[1]), j,
            format_number(*pairs[j].restitution)));
    }
  }
}

}  // namespace

std::vector<double> restitution_table(const Config& c) {
  const size_t k = c.species.size();
  std::vector<double> e(k * k, c.system.restitution);
  for (const RestitutionPair& p : c.restitution_pairs) {
    const auto s = index_of(c.species, p.species.at(0)), t = index_of(c.species, p.species.at(1));
    e[*s * k + *t] = e[*t * k + *s] = *p.restitution;
  }
  return e;
}

bool dissipative(const Config& c) {
  if (c.species.empty()) return c.system.restitution < 1;
  const std::vector<double> e = restitution_table(c);
  return std::any_of(e.begin(), e.end(), [](double x) { return x < 1; });
}

namespace config_detail {

SpeciesTrio check_species(Config& c, std::optional<int64_t> n_given) {
  check_pairs(c);
  SpeciesTrio out;
  auto& sp = c.species;
  if (sp.empty()) return out;
  check_names(sp);
  if (!c.system.initial.empty()) {
    // The file gives every particle's species (io/initial_state_file.hpp): counts may repeat
    // what it holds (the written config.toml does), fractions are not used.
    check_size_ratio(sp);
    for (size_t i = 0; i < sp.size(); ++i)
      if (sp[i].fraction)
        throw InputError(fmt::format(
            "species[{}].fraction is given with system.initial = \"{}\": the file gives the "
            "species of every particle (leave it out)",
            i, quote_value(c.system.initial)));
    return out;
  }
  const bool counts = sp[0].count > 0;
  for (size_t i = 0; i < sp.size(); ++i) {
    const bool has_count = sp[i].count > 0, has_fraction = sp[i].fraction.has_value();
    if (has_count == has_fraction)
      throw InputError(fmt::format("species[{}] must give exactly one of count and fraction", i));
    if (has_count != counts)
      throw InputError(fmt::format(
          "species[{}].{} but species[0] gives {}: every species gives a count, or every "
          "species a fraction",
          i, has_count ? "count is given" : "fraction is given",
          counts ? "a count" : "a fraction"));
  }
  check_size_ratio(sp);
  if (counts) {
    int64_t n = 0;
    for (const auto& s : sp) n += s.count;
    if (n > config_schema::kMaxParticles)
      throw InputError(
          fmt::format("the [[species]] counts sum to {}: above the maximum {} "
                      "(memory guard)",
                      n, config_schema::kMaxParticles));
    if (n_given && *n_given != n)
      throw InputError(fmt::format(
          "system.n_particles = {} but the [[species]] counts sum to {}: they must agree (or "
          "leave system.n_particles out)",
          *n_given, n));
    out.n_particles = n;
    out.sigma3 = sigma3_of_counts(sp);
    return out;
  }
  double sum = 0, sigma3 = 0;
  for (const auto& s : sp) {
    sum += *s.fraction;
    sigma3 += *s.fraction * s.diameter * s.diameter * s.diameter;
  }
  // Fractions written to 1e-9 (0.333333333 for a third) sum to 1 within K * 1e-9.
  const double tol = 1e-9 * static_cast<double>(sp.size());
  if (!(std::fabs(sum - 1) <= tol))
    throw InputError(
        fmt::format("the [[species]] fractions sum to {}: they must sum to 1 (within {})",
                    format_number(sum), format_number(tol)));
  if (n_given) {
    apportion(sp, *n_given);
    out.sigma3 = sigma3_of_counts(sp);
  } else {
    out.sigma3 = sigma3 / sum;
  }
  return out;
}

void resolve_initial_species(Config& c, const std::vector<uint8_t>& of_id) {
  std::vector<int64_t> n(c.species.size(), 0);
  for (uint8_t s : of_id) ++n[s];
  for (size_t s = 0; s < c.species.size(); ++s) {
    if (c.species[s].count > 0 && c.species[s].count != n[s])
      throw InputError(fmt::format(
          "species[{}].count = {} disagrees with system.initial = \"{}\" ({} particles of "
          "species \"{}\"; the counts come from the file: leave it out)",
          s, c.species[s].count, quote_value(c.system.initial), n[s], c.species[s].name));
    if (n[s] == 0)
      throw InputError(fmt::format(
          "species[{}] (\"{}\") has no particle in system.initial = \"{}\": every species "
          "needs one",
          s, c.species[s].name, quote_value(c.system.initial)));
    c.species[s].count = n[s];
  }
}

void resolve_species(Config& c) {
  auto& sp = c.species;
  if (sp.empty()) return;
  if (sp[0].fraction) apportion(sp, c.system.n_particles);
  double sigma_max = 0;
  for (const auto& s : sp) sigma_max = std::max(sigma_max, s.diameter);
  if (!(c.system.box_length >= kMinBoxLength * sigma_max))
    throw InputError(fmt::format(
        "system.box_length = {:.6g} is below the minimum {} largest diameters = {:.6g} (the "
        "cell list and the minimum-image convention): use more particles or a lower "
        "volume fraction",
        c.system.box_length, format_number(kMinBoxLength), kMinBoxLength * sigma_max));
}

}  // namespace config_detail

}  // namespace grangas
