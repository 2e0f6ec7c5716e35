// io/config_reader.hpp — typed, checked access to one [table] of a parsed TOML document.
//
// Internal to grangas_io. TableReader rejects unknown keys up front and turns a
// wrong TOML type into an InputError that names `table.key` and what was expected,
// so the per-table readers only deal with ranges.
#pragma once
#include <toml++/toml.h>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace grangas::config_detail {

// Short one-line rendering of a TOML node for error messages ("\"abc\"", "[1, 2]").
std::string describe_node(const toml::node& node);

class TableReader {
 public:
  // `root` is the whole document; a missing [name] table reads as empty.
  TableReader(const toml::table& root, std::string_view name,
              std::span<const std::string_view> allowed_keys);
  // One element of an array of tables, named `name` ("species[0]") in every message.
  TableReader(const toml::table* element, std::string name,
              std::span<const std::string_view> allowed_keys);

  // "table.key", the name used in every message.
  std::string name(std::string_view key) const;
  bool has(std::string_view key) const;

  // Each getter returns nullopt when the key is absent and throws InputError when
  // the value has the wrong type; `expect` completes "must be ..." in that message.
  std::optional<double> number(std::string_view key, std::string_view expect) const;
  std::optional<int64_t> integer(std::string_view key, std::string_view expect) const;
  std::optional<bool> boolean(std::string_view key) const;
  std::optional<std::string> string(std::string_view key, std::string_view expect) const;
  // An array of exactly two numbers.
  std::optional<std::vector<double>> pair(std::string_view key, std::string_view expect) const;
  // An array of exactly two strings.
  std::optional<std::vector<std::string>> string_pair(std::string_view key,
                                                      std::string_view expect) const;

 private:
  void check_keys(std::span<const std::string_view> allowed_keys) const;
  [[noreturn]] void type_error(std::string_view key, const toml::node& node,
                               std::string_view expect) const;
  const toml::node* get(std::string_view key) const;

  const toml::table* table_ = nullptr;
  std::string table_name_;
};

// Rejects top-level keys that are not one of the schema's tables or arrays of tables.
void check_top_level(const toml::table& root);

}  // namespace grangas::config_detail
