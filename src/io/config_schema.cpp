// io/config_schema.cpp — TOML text of values and the key list, derived from the schema tables.
#include "io/config_schema.hpp"

#include <fmt/format.h>

#include "io/config_checks.hpp"

namespace grangas::config_schema {

// Shortest round-trip text, with ".0" so that it stays a float on re-reading.
std::string toml_text(double v) {
  std::string s = format_number(v);
  if (s.find_first_of(".eEni") == std::string::npos) s += ".0";
  return s;
}
std::string toml_text(int64_t v) {
  return fmt::format("{}", v);
}
std::string toml_text(uint64_t v) {
  return fmt::format("{}", v);
}
std::string toml_text(int v) {
  return fmt::format("{}", v);
}
std::string toml_text(bool v) {
  return v ? "true" : "false";
}
std::string toml_text(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\u{:04X}", static_cast<unsigned>(c));
    } else {
      out += c;
    }
  }
  return out + "\"";
}
std::string toml_text(const std::vector<double>& w) {
  std::string out = "[";
  for (size_t i = 0; i < w.size(); ++i) out += (i ? ", " : "") + toml_text(w[i]);
  return out + "]";
}

std::string toml_text(const std::vector<std::string>& w) {
  std::string out = "[";
  for (size_t i = 0; i < w.size(); ++i) out += (i ? ", " : "") + toml_text(w[i]);
  return out + "]";
}

namespace {

std::string default_text(const std::optional<double>& v) {
  return v ? toml_text(*v) : "not given";
}
template <class T>
std::string default_text(const T& v) {
  return toml_text(v);
}

template <class S, class Keys>
void append_keys(std::vector<KeyInfo>& out, std::string_view table, const Keys& keys, const S& s) {
  for (const auto& k : keys) {
    KeyInfo info{std::string(table), std::string(k.name), std::string(k.default_doc),
                 std::string(k.expect), std::string(k.doc)};
    if (info.default_text.empty()) {
      info.default_text = std::visit([&](auto m) { return default_text(s.*m); }, k.member);
    }
    out.push_back(std::move(info));
  }
}

}  // namespace

std::vector<KeyInfo> key_infos() {
  std::vector<KeyInfo> out;
  const Config defaults;
  for_each_table(
      [&](const auto& table) { append_keys(out, table.name, table.keys, defaults.*table.member); });
  // An array table's defaults are those of one element.
  for_each_array_table([&](const auto& table) {
    static const typename std::remove_cvref_t<decltype(defaults.*table.member)>::value_type
        element{};
    append_keys(out, table.name, table.keys, element);
  });
  return out;
}

std::vector<std::string> table_names() {
  std::vector<std::string> out;
  for_each_table([&](const auto& table) { out.emplace_back(table.name); });
  return out;
}

std::vector<std::string> array_table_names() {
  std::vector<std::string> out;
  for_each_array_table([&](const auto& table) { out.emplace_back(table.name); });
  return out;
}

}  // namespace grangas::config_schema
