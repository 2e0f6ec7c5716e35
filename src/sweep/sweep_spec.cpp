// sweep/sweep_spec.cpp — parsing a sweep file into checked points (see sweep_spec.hpp).
#include "sweep/sweep_spec.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <set>
#include <sstream>
#include <tuple>

#include "core/errors.hpp"
#include "io/config_checks.hpp"
#include "io/error_text.hpp"
#include "run/plan_checks.hpp"

namespace grangas {

namespace {

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\u{:04X}", unsigned(c));
      continue;
    }
    out += c;
  }
  return out + "\"";
}

// A TOML value as text that reads back identically (numbers in shortest round-trip form).
std::string value_text(const toml::node& n, const std::string& where) {
  if (auto v = n.as_integer()) return fmt::format("{}", v->get());
  if (auto v = n.as_floating_point()) {
    std::string s = format_number(v->get());
    if (s.find_first_of(".eEni") == std::string::npos) s += ".0";
    return s;
  }
  if (auto v = n.as_boolean()) return v->get() ? "true" : "false";
  if (auto v = n.as_string()) return quote(v->get());
  if (auto a = n.as_array()) {
    std::string out = "[";
    for (size_t i = 0; i < a->size(); ++i) {
      if (a->get(i)->is_array() || a->get(i)->is_table())
        throw InputError(
            fmt::format("{}: nested arrays and tables are not run config values", where));
      out += (i ? ", " : "") + value_text(*a->get(i), where);
    }
    return out + "]";
  }
  throw InputError(fmt::format("{}: a table or date is not a run config value", where));
}

// The value as it appears in a point's name.
std::string name_text(const toml::node& n, const std::string& where) {
  std::string s;
  if (auto v = n.as_string())
    s = v->get();
  else if (auto v = n.as_floating_point())
    s = format_number(v->get());
  else if (auto a = n.as_array()) {
    for (size_t i = 0; i < a->size(); ++i) s += (i ? "," : "") + name_text(*a->get(i), where);
  } else
    s = value_text(n, where);
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '+' ||
          c == '-' || c == ','))
      c = '_';
  return s;
}

// [base.<table>] -> "[<table>]\nkey = value\n..." (a run config).
std::string base_text(const toml::table& base) {
  std::string out;
  for (const auto& [table, node] : base) {
    const toml::table* t = node.as_table();
    if (t == nullptr)
      throw InputError(
          fmt::format("base.{} must be a table such as [base.system]", quote_value(table.str())));
    out += fmt::format("[{}]\n", std::string(table.str()));
    for (const auto& [key, value] : *t)
      out += fmt::format(
          "{} = {}\n", quote(std::string(key.str())),
          value_text(value, quote_value(fmt::format("base.{}.{}", table.str(), key.str()))));
  }
  return out;
}

struct GridKey {
  std::string key;  // "table.key", or "method"
  const toml::array* values;
  toml::source_position at;
};

bool before(const toml::source_position& a, const toml::source_position& b) {
  return a.line != b.line ? a.line < b.line : a.column < b.column;
}

// "table.key", or the one bare key "method".
void check_key_form(const std::string& key, const std::string& where) {
  if (key == "method") return;
  const size_t dot = key.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == key.size() ||
      key.find('.', dot + 1) != std::string::npos)
    throw InputError(fmt::format("{} key \"{}\" must have the form \"table.key\" (or be method)",
                                 where, quote_value(key)));
}

std::vector<GridKey> grid_keys(const toml::table& grid) {
  std::vector<GridKey> keys;
  auto add = [&](const std::string& key, const toml::node& node) {
    const toml::array* a = node.as_array();
    if (a == nullptr || a->empty() || a->size() > kMaxSweepPoints)
      throw InputError(fmt::format("grid.\"{}\" must be a non-empty list of values (at most {})",
                                   quote_value(key), kMaxSweepPoints));
    check_key_form(key, "grid");
    keys.push_back({key, a, node.source().begin});
  };
  for (const auto& [k, node] : grid) {
    if (const toml::table* sub = node.as_table()) {  // [grid.system] restitution = [...]
      for (const auto& [k2, n2] : *sub) add(std::string(k.str()) + "." + std::string(k2.str()), n2);
    } else {
      add(std::string(k.str()), node);
    }
  }
  std::stable_sort(keys.begin(), keys.end(),
                   [](const GridKey& a, const GridKey& b) { return before(a.at, b.at); });
  return keys;
}

Method method_of(const toml::node& v, const std::string& where) {
  const auto* s = v.as_string();
  if (s != nullptr && s->get() == "md") return Method::md;
  if (s != nullptr && s->get() == "dsmc") return Method::dsmc;
  throw InputError(
      fmt::format("{} = {} must be \"md\" or \"dsmc\"", where, quote_value(value_text(v, where))));
}

// One point before it is checked: its name and its (key, value) pairs in file order.
struct RawPoint {
  std::string name;
  std::vector<std::pair<std::string, const toml::node*>> values;
};

// The grid's product, the last key varying fastest.
std::vector<RawPoint> grid_points(const std::vector<GridKey>& keys) {
  size_t total = 1;
  std::set<std::string> last_names, clashes;
  for (const GridKey& g : keys) {
    total *= g.values->size();
    if (total > kMaxSweepPoints)
      throw InputError(fmt::format("the grid has more than {} points", kMaxSweepPoints));
    const std::string last = g.key.substr(g.key.find('.') + 1);
    if (!last_names.insert(last).second) clashes.insert(last);
  }
  std::vector<RawPoint> out;
  for (size_t p = 0; p < total; ++p) {
    RawPoint pt;
    size_t rest = p;
    std::vector<size_t> index(keys.size());
    for (size_t k = keys.size(); k-- > 0;) {
      index[k] = rest % keys[k].values->size();
      rest /= keys[k].values->size();
    }
    for (size_t k = 0; k < keys.size(); ++k) {
      const toml::node& v = *keys[k].values->get(index[k]);
      const std::string where = fmt::format("grid.\"{}\"", quote_value(keys[k].key));
      pt.values.emplace_back(keys[k].key, &v);
      const std::string last = keys[k].key.substr(keys[k].key.find('.') + 1);
      pt.name += fmt::format("{}{}={}", k ? "_" : "", clashes.count(last) ? keys[k].key : last,
                             name_text(v, where));
    }
    if (pt.name.empty()) pt.name = "base";
    out.push_back(std::move(pt));
  }
  return out;
}

// [points."name"]: "table.key" = value, [points."name".table] key = value, method = "...".
std::vector<RawPoint> listed_points(const toml::table& points, std::vector<std::string>& keys) {
  struct Entry {
    RawPoint pt;
    toml::source_position at;
  };
  std::vector<Entry> entries;
  for (const auto& [name_key, node] : points) {
    const std::string name(name_key.str());
    const std::string where = fmt::format("points.\"{}\"", quote_value(name));
    const toml::table* t = node.as_table();
    if (t == nullptr) throw InputError(fmt::format("{} must be a table of values", where));
    const bool ok_name = !name.empty() && name != "." && name != ".." &&
                         std::all_of(name.begin(), name.end(), [](char c) {
                           return std::isalnum(static_cast<unsigned char>(c)) || c == '.' ||
                                  c == '_' || c == '+' || c == '-' || c == ',' || c == '=';
                         });
    if (!ok_name)
      throw InputError(
          fmt::format("point name '{}' must be a directory name of letters, digits and ._+-,=",
                      quote_value(name)));
    std::vector<std::tuple<toml::source_position, std::string, const toml::node*>> values;
    for (const auto& [k, v] : *t) {
      if (const toml::table* sub = v.as_table()) {
        for (const auto& [k2, v2] : *sub)
          values.emplace_back(v2.source().begin, std::string(k.str()) + "." + std::string(k2.str()),
                              &v2);
      } else {
        values.emplace_back(v.source().begin, std::string(k.str()), &v);
      }
    }
    std::stable_sort(values.begin(), values.end(), [](const auto& a, const auto& b) {
      return before(std::get<0>(a), std::get<0>(b));
    });
    Entry e{{name, {}}, node.source().begin};
    for (const auto& [at, key, v] : values) {
      check_key_form(key, where);
      e.pt.values.emplace_back(key, v);
    }
    if (entries.size() >= kMaxSweepPoints)
      throw InputError(fmt::format("the sweep has more than {} points", kMaxSweepPoints));
    entries.push_back(std::move(e));
  }
  std::stable_sort(entries.begin(), entries.end(),
                   [](const Entry& a, const Entry& b) { return before(a.at, b.at); });
  std::vector<RawPoint> out;
  for (Entry& e : entries) {
    for (const auto& [key, v] : e.pt.values)
      if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
    out.push_back(std::move(e.pt));
  }
  return out;
}

}  // namespace

SweepSpec parse_sweep(const std::string& text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("TOML syntax error in {} at line {}, column {}: {}",
                                 quote_value(source), e.source().begin.line,
                                 e.source().begin.column, quote_value(e.description())));
  }
  for (const auto& [k, node] : root)
    if (k != "base" && k != "grid" && k != "points")
      throw InputError(fmt::format("unknown table '{}' in {} (allowed: base, grid, points)",
                                   quote_value(k.str()), quote_value(source)));
  const toml::table empty;
  const toml::table* base = root.contains("base") ? root["base"].as_table() : &empty;
  const toml::table* grid = root.contains("grid") ? root["grid"].as_table() : &empty;
  const toml::table* listed = root.contains("points") ? root["points"].as_table() : &empty;
  if (base == nullptr || grid == nullptr || listed == nullptr)
    throw InputError(
        fmt::format("base, grid and points in {} must be tables", quote_value(source)));
  if (!grid->empty() && !listed->empty())
    throw InputError(fmt::format("{} has both a [grid] and [points]; a sweep is one or the other",
                                 quote_value(source)));

  SweepSpec spec;
  spec.text = text;
  const std::string config_text = base_text(*base);
  std::vector<RawPoint> raw;
  if (listed->empty()) {
    const std::vector<GridKey> keys = grid_keys(*grid);
    for (const GridKey& g : keys) spec.keys.push_back(g.key);
    if (std::set<std::string>(spec.keys.begin(), spec.keys.end()).size() != spec.keys.size())
      throw InputError(fmt::format("a grid key appears twice in {}", quote_value(source)));
    raw = grid_points(keys);
  } else {
    raw = listed_points(*listed, spec.keys);
  }

  std::set<std::string> names;
  for (RawPoint& r : raw) {
    SweepPoint pt;
    pt.name = std::move(r.name);
    std::vector<std::string> overrides;
    pt.values.assign(spec.keys.size(), "");
    for (const auto& [key, v] : r.values) {
      const std::string where =
          listed->empty()
              ? fmt::format("grid.\"{}\"", quote_value(key))
              : fmt::format("points.\"{}\".\"{}\"", quote_value(pt.name), quote_value(key));
      const std::string text_value = value_text(*v, where);
      pt.values[size_t(std::find(spec.keys.begin(), spec.keys.end(), key) - spec.keys.begin())] =
          text_value;
      if (key == "method")
        pt.method = method_of(*v, where);
      else
        overrides.push_back(key + "=" + text_value);
    }
    for (size_t k = 0; k < spec.keys.size(); ++k)  // the default method, spelled out
      if (spec.keys[k] == "method" && pt.values[k].empty()) pt.values[k] = "\"md\"";
    try {
      pt.config = parse_config(config_text, overrides);
      // An MD point: the run's own plan checks (run/plan_checks.hpp; memory is the sweep's,
      // sweep.cpp). A DSMC point has the checks of grangas dsmc, not the engine's.
      if (pt.method == Method::md) {
        RunCheckOptions check;
        check.memory = false;
        validate_run(pt.config, check);
      }
    } catch (const InputError& e) {
      throw InputError(fmt::format("sweep point '{}': {}", quote_value(pt.name), e.what()));
    }
    if (!names.insert(pt.name).second)
      throw InputError(fmt::format("two sweep points are both named '{}'", quote_value(pt.name)));
    const Config& c = pt.config;
    pt.cost = double(c.system.n_particles) *
              (c.run.equilibration +
               double(c.run.data_sets) * c.run.data_set_interval / double(c.run.replicas));
    spec.points.push_back(std::move(pt));
  }
  return spec;
}

SweepSpec load_sweep_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("sweep file '{}' cannot be read", quote_value(path)));
  std::ostringstream s;
  s << in.rdbuf();
  return parse_sweep(s.str(), "'" + path + "'");
}

}  // namespace grangas
