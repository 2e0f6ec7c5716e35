// io/config_toml.cpp — to_toml: the resolved Config as a TOML file that parses back identically.
//
// Written key by key from the schema (io/config_schema.hpp) rather than through toml++'s
// formatter so that doubles use the shortest text that reads back bit for bit ("0.214", not
// "0.21399999999999999").
#include <fmt/format.h>

#include "io/config.hpp"
#include "io/config_schema.hpp"

namespace grangas {

namespace {

using config_schema::toml_text;

void line(std::string& out, std::string_view key, const std::string& value,
          std::string_view comment) {
  out += fmt::format("{:<19}= {:<21} # {}\n", key, value, comment);
}

template <class T>
void write_key(std::string& out, std::string_view key, const T& v, std::string_view doc) {
  line(out, key, toml_text(v), doc);
}

// An optional key that was not given is left out (a comment says so), so it stays not given.
void write_key(std::string& out, std::string_view key, const std::optional<double>& v,
               std::string_view doc) {
  if (v) {
    line(out, key, toml_text(*v), doc);
  } else {
    out += fmt::format("# {} not given: {}\n", key, doc);
  }
}

}  // namespace

std::string to_toml(const Config& c) {
  std::string out = "# grangas run configuration, fully resolved (see docs/config.md).\n";
  config_schema::for_each_table([&](const auto& table) {
    out += fmt::format("\n[{}]\n", table.name);
    const auto& s = c.*table.member;
    for (const auto& k : table.keys) {
      std::visit([&](auto m) { write_key(out, k.name, s.*m, k.doc); }, k.member);
    }
  });
  config_schema::for_each_array_table([&](const auto& table) {
    for (const auto& element : c.*table.member) {
      out += fmt::format("\n[[{}]]\n", table.name);
      for (const auto& k : table.keys) {
        std::visit([&](auto m) { write_key(out, k.name, element.*m, k.doc); }, k.member);
      }
    }
  });
  return out;
}

}  // namespace grangas
