// io/config_json.cpp — Config -> JSON, key for key as in the TOML file (from the schema).
#include "io/config_json.hpp"

#include "io/config_schema.hpp"

namespace grangas {

namespace {

template <class T>
nlohmann::json json_value(const T& v) {
  return v;
}
nlohmann::json json_value(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json config_json(const Config& c) {
  nlohmann::json j = nlohmann::json::object();
  config_schema::for_each_table([&](const auto& table) {
    nlohmann::json& t = j[std::string(table.name)] = nlohmann::json::object();
    const auto& s = c.*table.member;
    for (const auto& k : table.keys) {
      std::visit([&](auto m) { t[std::string(k.name)] = json_value(s.*m); }, k.member);
    }
  });
  // Arrays of tables: a JSON array of objects, present only when the config has elements.
  config_schema::for_each_array_table([&](const auto& table) {
    if ((c.*table.member).empty()) return;
    nlohmann::json& a = j[std::string(table.name)] = nlohmann::json::array();
    for (const auto& element : c.*table.member) {
      nlohmann::json t = nlohmann::json::object();
      for (const auto& k : table.keys) {
        std::visit([&](auto m) { t[std::string(k.name)] = json_value(element.*m); }, k.member);
      }
      a.push_back(std::move(t));
    }
  });
  return j;
}

}  // namespace grangas
