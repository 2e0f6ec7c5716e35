// io/config_tables.cpp — the schema-driven reader: types and single-key ranges of every key.
#include "io/config_tables.hpp"

#include <fmt/format.h>

#include <cmath>
#include <concepts>
#include <vector>

#include "core/errors.hpp"
#include "io/config_checks.hpp"
#include "io/config_reader.hpp"
#include "io/config_schema.hpp"
#include "io/error_text.hpp"

namespace grangas::config_detail {

namespace {

using config_schema::Check;
using config_schema::Key;
using Kind = Check::Kind;

std::string limit_text(double v, bool integer) {
  return integer ? fmt::format("{}", static_cast<int64_t>(v)) : format_number(v);
}

// The range part of Check; `text` is the value as the message shows it. Comparisons are
// written as !(inside) so that NaN always fails.
void check_range(const std::string& name, double v, const std::string& text, const Check& c,
                 bool integer) {
  const bool finite = std::isfinite(v);
  switch (c.kind) {
    case Kind::kInterval:
      if (!(finite && (c.lo_open ? v > c.lo : v >= c.lo) && (c.hi_open ? v < c.hi : v <= c.hi))) {
        throw InputError(fmt::format("{} = {} is outside the allowed range {}{}, {}{}{}", name,
                                     text, c.lo_open ? '(' : '[', limit_text(c.lo, integer),
                                     limit_text(c.hi, integer), c.hi_open ? ')' : ']', c.note));
      }
      break;
    case Kind::kAtLeast:
      if (!(finite && (c.lo_open ? v > c.lo : v >= c.lo))) {
        throw InputError(fmt::format("{} = {} must be {} {} {}{}", name, text,
                                     integer ? "an integer" : "a finite number",
                                     c.lo_open ? ">" : ">=", limit_text(c.lo, integer), c.note));
      }
      if (v > c.max) {
        throw InputError(fmt::format("{} = {} is above the maximum {}{}", name, text,
                                     limit_text(c.max, integer), c.max_note));
      }
      break;
    case Kind::kMinimum:
      if (!(finite && v >= c.lo)) {
        throw InputError(fmt::format("{} = {} is below the minimum {}{}", name, text,
                                     limit_text(c.lo, integer), c.note));
      }
      break;
    case Kind::kVolumeFraction:
      check_volume_fraction(name, v);
      break;
    case Kind::kNone:
    case Kind::kOneOf:
      break;
  }
}

void check_choice(const std::string& name, const std::string& v, const Check& c) {
  if (c.kind != Kind::kOneOf) return;
  for (std::string_view rest = c.note; !rest.empty();) {
    const size_t comma = rest.find(", ");
    if (rest.substr(0, comma) == v) return;
    rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 2);
  }
  throw InputError(fmt::format("{} = \"{}\" is not one of: {}", name, quote_value(v), c.note));
}

// One reader per member type; each returns whether the key was present.
template <class S>
bool read(const TableReader& t, const Key<S>& k, double& out) {
  const auto v = t.number(k.name, k.expect);
  if (v) check_range(t.name(k.name), *v, format_number(*v), k.check, false);
  if (v) out = *v;
  return v.has_value();
}
template <class S>
bool read(const TableReader& t, const Key<S>& k, std::optional<double>& out) {
  double v = 0;
  if (!read(t, k, v)) return false;
  out = v;
  return true;
}
template <class S, std::integral Int>
bool read(const TableReader& t, const Key<S>& k, Int& out) {
  const auto v = t.integer(k.name, k.expect);
  if (!v) return false;
  check_range(t.name(k.name), static_cast<double>(*v), fmt::format("{}", *v), k.check, true);
  out = static_cast<Int>(*v);
  return true;
}
template <class S>
bool read(const TableReader& t, const Key<S>& k, bool& out) {
  const auto v = t.boolean(k.name);
  if (v) out = *v;
  return v.has_value();
}
template <class S>
bool read(const TableReader& t, const Key<S>& k, std::string& out) {
  const auto v = t.string(k.name, k.expect);
  if (v) check_choice(t.name(k.name), *v, k.check);
  if (v) out = *v;
  return v.has_value();
}
template <class S>
bool read(const TableReader& t, const Key<S>& k, std::vector<double>& out) {
  const auto v = t.pair(k.name, k.expect);
  if (v) out = *v;
  return v.has_value();
}

template <class S>
bool read(const TableReader& t, const Key<S>& k, std::vector<std::string>& out) {
  const auto v = t.string_pair(k.name, k.expect);
  if (v) out = *v;
  return v.has_value();
}

}  // namespace

GivenKeys read_tables(const toml::table& root, Config& out) {
  GivenKeys given;
  config_schema::for_each_table([&](const auto& table) {
    std::vector<std::string_view> names;
    for (const auto& k : table.keys) names.push_back(k.name);
    const TableReader t(root, table.name, names);
    auto& s = out.*table.member;
    for (const auto& k : table.keys) {
      std::visit(
          [&](auto member) {
            if (read(t, k, s.*member)) given.insert(t.name(k.name));
          },
          k.member);
    }
  });
  // Arrays of tables: element i is "name[i]" in messages and in `given`.
  config_schema::for_each_array_table([&](const auto& table) {
    std::vector<std::string_view> names;
    for (const auto& k : table.keys) names.push_back(k.name);
    auto& list = out.*table.member;
    const toml::array* a = root.get_as<toml::array>(table.name);
    if (a == nullptr) return;
    for (size_t i = 0; i < a->size(); ++i) {
      const TableReader t(a->get(i)->as_table(), fmt::format("{}[{}]", table.name, i), names);
      auto& s = list.emplace_back();
      for (const auto& k : table.keys) {
        std::visit(
            [&](auto member) {
              if (read(t, k, s.*member)) given.insert(t.name(k.name));
            },
            k.member);
      }
    }
  });
  return given;
}

}  // namespace grangas::config_detail
