// sweep/sweep_table.cpp — sweep.csv and sweep.h5 (see sweep_table.hpp).
#include "sweep/sweep_table.hpp"

#include <fmt/format.h>

#include <cmath>
#include <set>

#include "io/atomic_file.hpp"
#include "io/h5_file.hpp"

namespace grangas {

namespace {

namespace fs = std::filesystem;

bool wall_clock(const std::string& key) {
  return key.find("wall_seconds") != std::string::npos ||
         key.find("per_second") != std::string::npos;
}

void flatten(const nlohmann::json& j, const std::string& prefix,
             std::map<std::string, double>& out) {
  for (const auto& [k, v] : j.items()) {
    const std::string key = prefix.empty() ? k : prefix + "." + k;
    if (v.is_object())
      flatten(v, key, out);
    else if (v.is_number() && !wall_clock(key))
      out[key] = v.get<double>();
    else if (v.is_boolean())
      out[key] = v.get<bool>() ? 1.0 : 0.0;
  }
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return q + "\"";
}

std::vector<std::string> columns(const std::vector<PointOutcome>& rows) {
  std::set<std::string> cols;
  for (const PointOutcome& r : rows)
    for (const auto& [k, v] : summary_numbers(r.summary)) cols.insert(k);
  cols.erase("exit_code");
  return {cols.begin(), cols.end()};
}

// Through io/h5_file: built in memory, written atomically; every failure one line.
void write_h5(const fs::path& path, const SweepSpec& spec, const std::vector<PointOutcome>& rows) {
  h5::File f(path.string());
  f.attr_string("", "format", "grangas-sweep");
  f.attr_int("", "format_version", 2);
  f.attr_string("", "sweep_toml", spec.text);
  std::vector<std::string> names, status, error;
  std::vector<double> codes;
  for (size_t p = 0; p < rows.size(); ++p) {
    names.push_back(spec.points[p].name);
    status.push_back(rows[p].status);
    error.push_back(rows[p].error);
    codes.push_back(rows[p].exit_code);
  }
  f.write_strings("", "point", names);
  f.write_strings("", "status", status);
  f.write_strings("", "error", error);
  f.write_1d_int("", "exit_code", codes);
  f.group("grid");
  for (size_t k = 0; k < spec.keys.size(); ++k) {
    std::vector<std::string> v;
    for (const SweepPoint& pt : spec.points) v.push_back(pt.values[k]);
    f.write_strings("grid", spec.keys[k], v);
  }
  f.group("values");
  std::vector<std::map<std::string, double>> nums;
  for (const PointOutcome& r : rows) nums.push_back(summary_numbers(r.summary));
  for (const std::string& c : columns(rows)) {
    std::vector<double> v;
    for (const auto& m : nums) v.push_back(m.count(c) ? m.at(c) : std::nan(""));
    f.write_1d("values", c, v);
  }
  f.close();
}

}  // namespace

std::map<std::string, double> summary_numbers(const nlohmann::json& summary) {
  std::map<std::string, double> out;
  if (summary.is_object()) flatten(summary, "", out);
  return out;
}

std::string sweep_csv(const SweepSpec& spec, const std::vector<PointOutcome>& rows) {
  const std::vector<std::string> cols = columns(rows);
  std::string out = "point";
  for (const std::string& k : spec.keys) out += "," + csv_field(k);
  out += ",status,exit_code,error";
  for (const std::string& c : cols) out += "," + csv_field(c);
  out += "\n";
  for (size_t p = 0; p < rows.size(); ++p) {
    out += csv_field(spec.points[p].name);
    for (const std::string& v : spec.points[p].values) out += "," + csv_field(v);
    out += fmt::format(",{},{},{}", rows[p].status, rows[p].exit_code, csv_field(rows[p].error));
    const std::map<std::string, double> m = summary_numbers(rows[p].summary);
    for (const std::string& c : cols)
      out += m.count(c) && std::isfinite(m.at(c)) ? fmt::format(",{}", m.at(c)) : std::string(",");
    out += "\n";
  }
  return out;
}

void write_sweep_table(const fs::path& dir, const SweepSpec& spec,
                       const std::vector<PointOutcome>& rows) {
  write_file_atomic(dir / "sweep.csv", sweep_csv(spec, rows));
  write_h5(dir / "sweep.h5", spec, rows);
}

}  // namespace grangas
