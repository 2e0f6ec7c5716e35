// io/config.cpp — parse_config / load_config_file: TOML text + overrides -> resolved Config.
//
// Order: parse the TOML (syntax errors carry line and column), merge each
// `--set table.key=value` into the document, read every table by the schema (types and
// single-key ranges, io/config_schema.hpp), then resolve and check the values that couple keys.
#include "io/config.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "core/errors.hpp"
#include "io/config_checks.hpp"
#include "io/config_reader.hpp"
#include "io/config_schema.hpp"
#include "io/config_species.hpp"
#include "io/config_tables.hpp"
#include "io/error_text.hpp"
#include "io/initial_state_file.hpp"
#include "io/protocol.hpp"

namespace grangas {

namespace {

using config_detail::GivenKeys;
using config_schema::kMaxParticles;
using config_schema::kMinBoxLength;

// Which of the trio N, nu, L the document gave explicitly (nullopt = absent).
struct SystemGiven {
  std::optional<int64_t> n_particles;
  std::optional<double> volume_fraction;
  std::optional<double> box_length;
};

toml::table parse_toml(std::string_view text, std::string_view source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("TOML syntax error in {} at line {}, column {}: {}",
                                 quote_value(source), e.source().begin.line,
                                 e.source().begin.column, quote_value(e.description())));
  }
}

std::string_view trim(std::string_view s) {
  const size_t b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// The value of `--set table.key=value` read as TOML; text that is not a TOML
// value (a bare word such as `none`) is taken as a string.
toml::table override_value(std::string_view value) {
  try {
    toml::table t = toml::parse(fmt::format("v = {}", value));
    if (t.size() == 1 && t.contains("v")) return t;
  } catch (const toml::parse_error&) {
  }
  toml::table t;
  t.insert("v", std::string(trim(value)));
  return t;
}

// `--set species.NAME.key=value`: the key of the [[species]] table named NAME (a sweep axis
// over one species' mass or diameter).
bool apply_species_override(toml::table& root, std::string_view item, std::string_view path,
                            std::string_view value) {
  const size_t d1 = path.find('.'), d2 = path.find('.', d1 + 1);
  if (d1 == std::string_view::npos || d2 == std::string_view::npos ||
      path.substr(0, d1) != "species")
    return false;
  const std::string name(path.substr(d1 + 1, d2 - d1 - 1)), key(path.substr(d2 + 1));
  toml::array* list = root.get_as<toml::array>("species");
  toml::table* target = nullptr;
  for (size_t i = 0; list != nullptr && i < list->size(); ++i) {
    toml::table* t = list->get(i)->as_table();
    const auto* n = t == nullptr ? nullptr : t->get_as<std::string>("name");
    if (n != nullptr && n->get() == name) target = t;
  }
  if (target == nullptr || key.empty() || key.find('.') != std::string::npos)
    throw InputError(fmt::format(
        "--set '{}': {}", quote_value(item),
        target == nullptr ? "no [[species]] table has name = \"" + quote_value(name) + "\""
                          : std::string("must be species.NAME.key=value")));
  toml::table parsed = override_value(value);
  parsed.get("v")->visit([&](auto& node) { target->insert_or_assign(key, node); });
  return true;
}

void apply_override(toml::table& root, std::string_view item) {
  const size_t eq = item.find('=');
  const std::string_view path = trim(item.substr(0, std::min(eq, item.size())));
  if (eq != std::string_view::npos && apply_species_override(root, item, path, item.substr(eq + 1)))
    return;
  const size_t dot = path.find('.');
  if (eq == std::string_view::npos || dot == std::string_view::npos ||
      path.find('.', dot + 1) != std::string_view::npos || dot == 0 || dot + 1 == path.size()) {
    throw InputError(
        fmt::format("--set '{}' must have the form table.key=value", quote_value(item)));
  }
  const std::string table(path.substr(0, dot));
  const std::string key(path.substr(dot + 1));
  const std::vector<std::string> tables = config_schema::table_names();
  if (std::find(tables.begin(), tables.end(), table) == tables.end()) {
    config_detail::check_top_level(toml::table{{table, toml::table{}}});  // throws: unknown table
  }
  if (!root.contains(table)) root.insert(table, toml::table{});
  toml::table* target = root.get_as<toml::table>(table);
  if (target == nullptr) config_detail::check_top_level(root);  // throws: not a table
  toml::table parsed = override_value(item.substr(eq + 1));
  parsed.get("v")->visit([&](auto& node) { target->insert_or_assign(key, node); });
}

// Any two of (N, nu, L) fix the third; a lone one is completed from the defaults,
// keeping the default volume fraction when N or L is given. nu = N pi <sigma^3> / (6 L^3),
// sigma3 = <sigma^3> of a mixture's species (exactly 1 for the one kind of sphere, so these
// products are today's bits).
void resolve_system(const SystemGiven& g, SystemConfig& s, double sigma3) {
  const SystemConfig defaults;
  constexpr double kPi = std::numbers::pi;
  auto n_from = [&](double nu, double l, const std::string& origin) {
    const double n = 6.0 * nu * l * l * l / (kPi * sigma3);
    if (!(n >= 1.5)) {
      throw InputError(fmt::format("system.n_particles = {}{} must be an integer >= 2",
                                   std::llround(n), origin));
    }
    if (n > static_cast<double>(kMaxParticles)) {
      throw InputError(fmt::format("system.n_particles = {}{} is above the maximum {}",
                                   format_number(std::round(n)), origin, kMaxParticles));
    }
    return static_cast<int64_t>(std::llround(n));
  };
  auto l_from = [&](int64_t n, double nu) {
    return std::cbrt(static_cast<double>(n) * kPi * sigma3 / (6.0 * nu));
  };
  const std::string lone_origin =
      " (set from the defaults; give two of n_particles, "
      "volume_fraction, box_length)";
  if (g.n_particles && g.volume_fraction && g.box_length) {
    s.n_particles = *g.n_particles;
    s.volume_fraction = *g.volume_fraction;
    s.box_length = *g.box_length;
    const double l3 = s.box_length * s.box_length * s.box_length;
    const double n_implied = 6.0 * s.volume_fraction * l3 / (kPi * sigma3);
    if (!(std::fabs(static_cast<double>(s.n_particles) - n_implied) <= 0.5)) {
      throw InputError(fmt::format(
          "system.n_particles = {}, system.volume_fraction = {} and system.box_length = {} "
          "disagree (6 nu L^3 / pi = {:.6g} particles, |difference| must be <= 0.5): give any two",
          s.n_particles, format_number(s.volume_fraction), format_number(s.box_length), n_implied));
    }
  } else if (g.n_particles && g.box_length) {
    s.n_particles = *g.n_particles;
    s.box_length = *g.box_length;
    s.volume_fraction = static_cast<double>(s.n_particles) * kPi * sigma3 /
                        (6.0 * s.box_length * s.box_length * s.box_length);
    check_volume_fraction("system.volume_fraction", s.volume_fraction,
                          fmt::format(" (from system.n_particles = {} and system.box_length = {})",
                                      s.n_particles, format_number(s.box_length)));
  } else if (g.volume_fraction && g.box_length) {
    s.volume_fraction = *g.volume_fraction;
    s.box_length = *g.box_length;
    s.n_particles =
        n_from(s.volume_fraction, s.box_length,
               fmt::format(" (from system.volume_fraction = {} and system.box_length = {})",
                           format_number(s.volume_fraction), format_number(s.box_length)));
  } else if (g.box_length) {
    s.volume_fraction = defaults.volume_fraction;
    s.box_length = *g.box_length;
    s.n_particles = n_from(s.volume_fraction, s.box_length, lone_origin);
  } else {
    s.n_particles = g.n_particles.value_or(defaults.n_particles);
    s.volume_fraction = g.volume_fraction.value_or(defaults.volume_fraction);
    s.box_length = l_from(s.n_particles, s.volume_fraction);
  }
  if (!(s.box_length >= kMinBoxLength)) {
    throw InputError(fmt::format(
        "system.box_length = {:.6g} (from system.n_particles = {} and system.volume_fraction = "
        "{}) is below the minimum {} particle diameters: use more particles",
        s.box_length, s.n_particles, format_number(s.volume_fraction),
        format_number(kMinBoxLength)));
  }
}

// N and the box of system.initial come from the file. A config may repeat them (to_toml writes
// the resolved values back) but a different value is refused by name.
void resolve_initial(const SystemGiven& g, Config& c) {
  SystemConfig& s = c.system;
  RunSpecies run;
  for (const SpeciesConfig& sp : c.species) {
    run.name.push_back(sp.name);
    run.diameter.push_back(sp.diameter);
    run.mass.push_back(sp.mass);
  }
  const InitialState st = read_initial_state(s.initial, run);
  if (!c.species.empty()) config_detail::resolve_initial_species(c, st.species);
  const int64_t n = static_cast<int64_t>(st.pos.size());
  const double l = st.box_length;
  double sigma3 = 1;  // <sigma^3> of the file's species
  if (!c.species.empty()) {
    double sum = 0;
    for (const SpeciesConfig& sp : c.species)
      sum += static_cast<double>(sp.count) * sp.diameter * sp.diameter * sp.diameter;
    sigma3 = sum / static_cast<double>(n);
  }
  const double nu = static_cast<double>(n) * std::numbers::pi * sigma3 / (6.0 * l * l * l);
  auto refuse = [&](const std::string& key, const std::string& value, const std::string& file) {
    throw InputError(fmt::format(
        "{} = {} disagrees with system.initial = \"{}\" ({}; N and the box come from the file: "
        "leave it out)",
        key, value, s.initial, file));
  };
  if (g.n_particles && *g.n_particles != n)
    refuse("system.n_particles", std::to_string(*g.n_particles), fmt::format("{} particles", n));
  if (g.box_length && *g.box_length != l)
    refuse("system.box_length", format_number(*g.box_length), "box " + format_number(l));
  // The file holds L; nu = N pi / (6 L^3) is recomputed from it. The run that wrote the file
  // had L = cbrt(N pi / (6 nu)): cbrt and the stored L are within 1 ulp, cubing triples that
  // and the four products of N pi / (6 L^3) add one each, so the nu given to that run comes
  // back within ~8 ulp (0.2 came back as 0.20000000000000018, 6.5 ulp). A relative 1e-14
  // (45 ulp) accepts every such repetition; the config's values are written with 17 digits,
  // so a nu that differs by more is a different one.
  constexpr double kNuTolerance = 1e-14;
  if (g.volume_fraction && !(std::fabs(*g.volume_fraction - nu) <= kNuTolerance * nu))
    refuse("system.volume_fraction", format_number(*g.volume_fraction),
           "volume fraction " + format_number(nu));
  s.n_particles = n;
  s.box_length = l;
  s.volume_fraction = nu;
  check_volume_fraction("system.volume_fraction", s.volume_fraction,
                        fmt::format(" (from system.initial = \"{}\")", s.initial));
}

// Free cooling: no forcing and dissipation. Replicas start from their own lattice states
// (replica seeds); from one system.initial state they would repeat each other (the dynamics
// is deterministic), so R > 1 needs the lattice start.
void check_cooling(const Config& c) {
  if (c.forcing.kind != "none")
    throw InputError(fmt::format(
        "forcing.kind = \"{}\" is not allowed with run.protocol = \"cooling\" (set it to none)",
        c.forcing.kind));
  if (!dissipative(c))
    throw InputError(c.species.empty()
                         ? "system.restitution = 1 with run.protocol = \"cooling\": must be < 1"
                         : "system.restitution = 1 and every [[restitution_pairs]] restitution = 1 "
                           "with run.protocol = \"cooling\": some pair must have e < 1");
  if (c.run.replicas != 1 && !c.system.initial.empty())
    throw InputError(fmt::format(
        "run.replicas = {} with run.protocol = \"cooling\" and system.initial: must be 1 (every "
        "replica would repeat the one state's deterministic cooling; use the lattice start)",
        c.run.replicas));
}

void resolve_kicked(int64_t n, ForcingConfig& f) {
  if (f.kicked == 0) {
    f.kicked = n % 2 == 0 ? n : n - 1;
    return;
  }
  if (f.kicked < 2 || f.kicked > n || f.kicked % 2 != 0) {
    throw InputError(fmt::format(
        "forcing.kicked = {} must be 0 (all) or an even integer in [2, {}] (system.n_particles; "
        "particles are kicked in pairs with opposite momenta, Sec. II)",
        f.kicked, n));
  }
}

// A fit window [lo, hi] inside [lo_limit, hi_limit]. A default window is clipped
// to the limit first so that small boxes run with the defaults.
void resolve_window(std::string_view name, std::vector<double>& w, bool given, double lo_limit,
                    double hi_limit, std::string_view limit_name) {
  if (!given) w[1] = std::min(w[1], hi_limit);
  if (!(std::isfinite(w[0]) && std::isfinite(w[1]) && lo_limit <= w[0] && w[0] < w[1] &&
        w[1] <= hi_limit)) {
    throw InputError(fmt::format(
        "{} = [{}, {}] must be an increasing pair [lo, hi] with {} <= lo < hi <= {} = {}{}", name,
        format_number(w[0]), format_number(w[1]), format_number(lo_limit), limit_name,
        format_number(hi_limit), given ? "" : " (default clipped to this box; set it explicitly)"));
  }
}

// replicas <= data_sets: every replica measures at least one data set.
void check_replicas(const RunConfig& r) {
  if (r.replicas < 1 || r.replicas > r.data_sets) {
    throw InputError(fmt::format(
        "run.replicas = {} is outside the allowed range [1, {}] (run.data_sets; every replica "
        "measures at least one data set)",
        r.replicas, r.data_sets));
  }
}

void resolve_measure(const GivenKeys& given, double box_length, MeasureConfig& m) {
  const double half_box = box_length / 2.0;
  if (m.r_max == 0) {
    m.r_max = std::min(30.0, half_box);
  } else if (!(m.r_max >= 1.0 + m.shell_width && m.r_max <= half_box)) {
    throw InputError(fmt::format(
        "measure.r_max = {} is outside the allowed range [1 + shell_width, L/2] = [{}, {}] "
        "(0 = min(30, L/2))",
        format_number(m.r_max), format_number(1.0 + m.shell_width), format_number(half_box)));
  }
  resolve_window("measure.tail_window", m.tail_window, given.contains("measure.tail_window"), 0.0,
                 m.speed_max, "measure.speed_max");
  resolve_window("measure.power_law_window", m.power_law_window,
                 given.contains("measure.power_law_window"), 1.0, m.r_max, "measure.r_max");
}

Config parse_document(std::string_view text, std::string_view source,
                      const std::vector<std::string>& overrides) {
  toml::table root = parse_toml(text, source);
  config_detail::check_top_level(root);
  for (const std::string& item : overrides) apply_override(root, item);
  Config c;
  const GivenKeys given = config_detail::read_tables(root, c);
  SystemGiven sys;
  if (given.contains("system.n_particles")) sys.n_particles = c.system.n_particles;
  if (given.contains("system.volume_fraction")) sys.volume_fraction = c.system.volume_fraction;
  if (given.contains("system.box_length")) sys.box_length = c.system.box_length;
  const config_detail::SpeciesTrio species = config_detail::check_species(c, sys.n_particles);
  if (species.n_particles) sys.n_particles = species.n_particles;
  if (c.system.initial.empty()) {
    resolve_system(sys, c.system, species.sigma3);
  } else {
    resolve_initial(sys, c);
  }
  config_detail::resolve_species(c);
  if (protocol_of(c) == Protocol::Cooling) check_cooling(c);
  resolve_kicked(c.system.n_particles, c.forcing);
  check_replicas(c.run);
  resolve_measure(given, c.system.box_length, c.measure);
  return c;
}

}  // namespace

Protocol protocol_of(const Config& c) {
  return c.run.protocol == "cooling" ? Protocol::Cooling : Protocol::Steady;
}

Config parse_config(const std::string& toml_text, const std::vector<std::string>& overrides) {
  return parse_document(toml_text, "the config", overrides);
}

Config load_config(const std::string& path, const std::vector<std::string>& overrides) {
  return path.empty() ? parse_config("", overrides) : load_config_file(path, overrides);
}

Config load_config_file(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw InputError(
        fmt::format("config file '{}' cannot be read: no such file", quote_value(path)));
  }
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(
        fmt::format("config file '{}' cannot be read: it is a directory", quote_value(path)));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(fmt::format("config file '{}' cannot be read: {}", quote_value(path),
                                 std::strerror(errno)));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(fmt::format("config file '{}' cannot be read", path));
  return parse_document(text.str(), fmt::format("'{}'", path), overrides);
}

}  // namespace grangas
