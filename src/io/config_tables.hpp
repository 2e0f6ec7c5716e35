// io/config_tables.hpp — reads every [table] of a parsed config document by the schema
// (io/config_schema.hpp). Internal to grangas_io.
//
// Each key present in the document is type-checked, range-checked (single-key ranges only)
// and stored over the struct default. Checks that couple keys live in config.cpp.
#pragma once
#include <toml++/toml.h>

#include <functional>
#include <set>
#include <string>

#include "io/config.hpp"

namespace grangas::config_detail {

// The keys the document gave explicitly, as "table.key".
using GivenKeys = std::set<std::string, std::less<>>;

GivenKeys read_tables(const toml::table& root, Config& out);

}  // namespace grangas::config_detail
