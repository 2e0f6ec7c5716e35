// io/config_reader.cpp — typed access to TOML tables with one-line error messages.
#include "io/config_reader.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <sstream>

#include "core/errors.hpp"
#include "io/config_checks.hpp"
#include "io/config_schema.hpp"
#include "io/error_text.hpp"

namespace grangas::config_detail {

namespace {

std::string join(std::span<const std::string_view> names) {
  std::string out;
  for (std::string_view n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

// Doubles with an integral value are accepted where an integer is expected
// (so `n_particles = 1e5` works), but nothing is silently truncated.
std::optional<int64_t> exact_integer(double v) {
  if (!std::isfinite(v) || std::trunc(v) != v || std::fabs(v) > 9.0e18) return std::nullopt;
  return static_cast<int64_t>(v);
}

std::string type_name(const toml::node& node) {
  std::ostringstream os;
  os << node.type();
  return os.str();
}

// "[system]", or "[[species]]" for an element "species[2]".
std::string display_table(const std::string& name) {
  const size_t bracket = name.find('[');
  return bracket == std::string::npos ? "[" + name + "]" : "[[" + name.substr(0, bracket) + "]]";
}

}  // namespace

std::string describe_node(const toml::node& node) {
  if (auto s = node.as_string()) return fmt::format("\"{}\"", quote_value(s->get()));
  if (auto d = node.as_floating_point()) return format_number(d->get());
  if (auto i = node.as_integer()) return fmt::format("{}", i->get());
  if (auto a = node.as_array()) {
    std::string out = "[";
    size_t k = 0;  // a long array: its first elements, then "..."
    for (; k < a->size() && out.size() <= kMaxQuoted; ++k)
      out += (k ? ", " : "") + describe_node(*a->get(k));
    return quote_value(out + (k < a->size() ? ", ...]" : "]"));
  }
  std::ostringstream os;
  node.visit([&os](const auto& n) { os << n; });
  return quote_value(os.str());
}

void check_top_level(const toml::table& root) {
  std::vector<std::string> tables = config_schema::table_names();
  const std::vector<std::string> arrays = config_schema::array_table_names();
  for (const auto& [key, node] : root) {
    bool known = false, array = false;
    for (const std::string& t : tables) known = known || key.str() == t;
    for (const std::string& t : arrays) array = array || key.str() == t;
    if (array) {
      if (!node.is_array_of_tables()) {
        throw InputError(fmt::format("'{}' must be an array of tables [[{}]] (got {} {})",
                                     quote_value(key.str()), quote_value(key.str()),
                                     type_name(node), describe_node(node)));
      }
      continue;
    }
    if (!known) {
      for (const std::string& t : arrays) tables.push_back("[" + t + "]");
      throw InputError(fmt::format("unknown {} '{}' (allowed tables: {})",
                                   node.is_table() ? "table" : "top-level key",
                                   quote_value(key.str()), fmt::join(tables, ", ")));
    }
    if (!node.is_table()) {
      throw InputError(fmt::format("'{}' must be a table [{}] (got {} {})", quote_value(key.str()),
                                   quote_value(key.str()), type_name(node), describe_node(node)));
    }
  }
}

TableReader::TableReader(const toml::table& root, std::string_view name,
                         std::span<const std::string_view> allowed_keys)
    : table_(root.get_as<toml::table>(name)), table_name_(name) {
  check_keys(allowed_keys);
}

TableReader::TableReader(const toml::table* element, std::string name,
                         std::span<const std::string_view> allowed_keys)
    : table_(element), table_name_(std::move(name)) {
  check_keys(allowed_keys);
}

void TableReader::check_keys(std::span<const std::string_view> allowed_keys) const {
  if (table_ == nullptr) return;
  for (const auto& [key, node] : *table_) {
    bool known = false;
    for (std::string_view k : allowed_keys) known = known || key.str() == k;
    if (!known) {
      throw InputError(fmt::format("unknown key '{}.{}' (allowed keys in {}: {})", table_name_,
                                   quote_value(key.str()), display_table(table_name_),
                                   join(allowed_keys)));
    }
  }
}

std::string TableReader::name(std::string_view key) const {
  return fmt::format("{}.{}", table_name_, key);
}

bool TableReader::has(std::string_view key) const {
  return get(key) != nullptr;
}

const toml::node* TableReader::get(std::string_view key) const {
  return table_ == nullptr ? nullptr : table_->get(key);
}

void TableReader::type_error(std::string_view key, const toml::node& node,
                             std::string_view expect) const {
  throw InputError(fmt::format("{} = {} must be {} (got {})", name(key), describe_node(node),
                               expect, type_name(node)));
}

std::optional<double> TableReader::number(std::string_view key, std::string_view expect) const {
  const toml::node* node = get(key);
  if (node == nullptr) return std::nullopt;
  if (auto d = node->as_floating_point()) return d->get();
  if (auto i = node->as_integer()) return static_cast<double>(i->get());
  type_error(key, *node, expect);
}

std::optional<int64_t> TableReader::integer(std::string_view key, std::string_view expect) const {
  const toml::node* node = get(key);
  if (node == nullptr) return std::nullopt;
  if (auto i = node->as_integer()) return i->get();
  if (auto d = node->as_floating_point()) {
    if (auto exact = exact_integer(d->get())) return exact;
  }
  type_error(key, *node, expect);
}

std::optional<bool> TableReader::boolean(std::string_view key) const {
  const toml::node* node = get(key);
  if (node == nullptr) return std::nullopt;
  if (auto b = node->as_boolean()) return b->get();
  type_error(key, *node, "true or false");
}

std::optional<std::string> TableReader::string(std::string_view key,
                                               std::string_view expect) const {
  const toml::node* node = get(key);
  if (node == nullptr) return std::nullopt;
  if (auto s = node->as_string()) return s->get();
  type_error(key, *node, expect);
}

std::optional<std::vector<double>> TableReader::pair(std::string_view key,
                                                     std::string_view expect) const {
  const toml::node* node = get(key);
  if (node == nullptr) return std::nullopt;
  const toml::array* a = node->as_array();
  if (a == nullptr || a->size() != 2) type_error(key, *node, expect);
  std::vector<double> out;
  for (const toml::node& e : *a) {
    if (auto d = e.as_floating_point()) {
      out.push_back(d->get());
    } else if (auto i = e.as_integer()) {
      out.push_back(static_cast<double>(i->get()));
    } else {
      type_error(key, *node, expect);
    }
  }
  return out;
}

std::optional<std::vector<std::string>> TableReader::string_pair(std::string_view key,
                                                                 std::string_view expect) const {
  const toml::node* node = get(key);
  if (node == nullptr) return std::nullopt;
  const toml::array* a = node->as_array();
  if (a == nullptr || a->size() != 2) type_error(key, *node, expect);
  std::vector<std::string> out;
  for (const toml::node& e : *a) {
    if (auto v = e.as_string()) {
      out.push_back(v->get());
    } else {
      type_error(key, *node, expect);
    }
  }
  return out;
}

}  // namespace grangas::config_detail
