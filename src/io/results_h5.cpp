// io/results_h5.cpp — layout of results.h5 and its atomic replacement.
#include "io/results_h5.hpp"

#include <algorithm>
#include <filesystem>
#include <map>

#include "io/atomic_file.hpp"
#include "io/h5_file.hpp"

namespace grangas {
namespace {

void put_meta(h5::File& f, const std::string& object, const measure::Meta& m) {
  f.attr_string(object, "quantity", m.quantity);
  f.attr_string(object, "units", m.units);
  f.attr_string(object, "equation", m.equation);
}

void put_run_scalars(h5::File& f, const nlohmann::json& extra) {
  f.group("run");
  if (!extra.is_object()) return;
  for (const auto& [key, v] : extra.items()) {
    if (v.is_boolean()) {
      f.attr_int("run", key, v.get<bool>() ? 1 : 0);
    } else if (v.is_number_integer()) {
      f.attr_int("run", key, v.get<int64_t>());
    } else if (v.is_number()) {
      f.attr_double("run", key, v.get<double>());
    } else if (v.is_string()) {
      f.attr_string("run", key, v.get<std::string>());
    } else {
      f.attr_string("run", key, v.dump());
    }
  }
}

// A 1D int64 dimension scale 0..n-1 named `name` in group `g`, with its meta.
void put_index_scale(h5::File& f, const std::string& g, const std::string& name, size_t n,
                     const measure::Meta& meta) {
  std::vector<double> index(n);
  for (size_t i = 0; i < n; ++i) index[i] = double(i);
  f.write_1d_int(g, name, index);
  f.make_scale(g + "/" + name, name);
  put_meta(f, g + "/" + name, meta);
}

// One curve: its datasets carry the attributes, and every axis of every dataset has a dimension
// scale in the curve group itself. netCDF-4 readers (xarray's h5netcdf) look a dimension up by
// its scale's name in the dataset's group and its ancestors, but attach as coordinates only the
// scales of the group opened, so the curve group holds copies of its axis and data set index.
void put_curve(h5::File& f, const measure::ResultCurve& c, size_t data_sets,
               const std::map<std::string, const measure::ResultAxis*>& axes) {
  const std::string g = c.group + "/" + c.name;
  if (c.integer) {
    f.write_2d_int(g, "per_set", c.per_set);
  } else {
    f.write_2d(g, "per_set", c.per_set);
  }
  f.write_1d(g, "mean", c.mean);
  f.write_1d(g, "std", c.std);
  f.write_1d_int(g, "count", c.count);
  put_meta(f, g, c.meta);
  f.attr_string(g, "axis", c.axis);
  f.attr_int(g, "data_sets", int64_t(c.per_set.size()));
  const std::string std_is = "sample standard deviation over data sets (paper's error bars)";
  f.attr_string(g, "std_is", std_is);
  for (const char* d : {"per_set", "mean", "std"}) put_meta(f, g + "/" + d, c.meta);
  f.attr_string(g + "/std", "std_is", std_is);
  f.attr_string(g + "/count", "quantity", "data sets contributing to each entry");
  f.attr_string(g + "/count", "units", "1");
  // Rows of per_set: the data set index, or (pooled_counts: one row) a row index.
  const bool per_data_set = c.per_set.size() == data_sets && data_sets > 0;
  const std::string rows = per_data_set ? "data_set" : "row";
  put_index_scale(f, g, rows, c.per_set.size(),
                  per_data_set ? measure::Meta{"data set index, in time order", "1", "Sec. II"}
                               : measure::Meta{"row of per_set (pooled over data sets)", "1", ""});
  // Columns: a copy of the group's axis when the lengths agree, else an entry index.
  const auto it = axes.find(c.group + "/" + c.axis);
  const bool has_axis =
      !c.axis.empty() && it != axes.end() && it->second->values.size() == c.mean.size();
  const std::string col = has_axis ? c.axis : "index";
  if (has_axis) {
    const measure::ResultAxis& a = *it->second;
    if (a.integer) {
      f.write_1d_int(g, col, a.values);
    } else {
      f.write_1d(g, col, a.values);
    }
    f.make_scale(g + "/" + col, col);
    put_meta(f, g + "/" + col, a.meta);
  } else {
    put_index_scale(f, g, col, c.mean.size(), {"entry index (the curve has no axis)", "1", ""});
  }
  for (const char* d : {"mean", "std", "count"}) f.attach_scale(g + "/" + d, g + "/" + col, 0);
  f.attach_scale(g + "/per_set", g + "/" + rows, 0);
  f.attach_scale(g + "/per_set", g + "/" + col, 1);
}

void write_contents(h5::File& f, const measure::ResultSet& rs, const std::string& config_toml,
                    const nlohmann::json& extra) {
  f.attr_string("", "format", "grangas results");
  f.attr_int("", "format_version", 3);
  f.attr_string("", "paper", "S. J. Moon, M. D. Shattuck, J. B. Swift, PRE 64, 031303 (2001)");
  f.attr_string("", "summary_json", rs.summary.dump());
  f.write_string("", "config_toml", config_toml);
  f.attr_string("config_toml", "quantity", "resolved run configuration (TOML)");
  put_run_scalars(f, extra);
  // The data set index: the rows of every per_set that has one row per data set.
  size_t data_sets = 0;
  for (const auto& c : rs.curves) data_sets = std::max(data_sets, c.per_set.size());
  put_index_scale(f, "data_sets", "data_set", data_sets,
                  {"data set index, in time order", "1", "Sec. II"});
  std::map<std::string, const measure::ResultAxis*> axes;
  for (const auto& a : rs.axes) {
    if (a.integer) {
      f.write_1d_int(a.group, a.name, a.values);
    } else {
      f.write_1d(a.group, a.name, a.values);
    }
    f.make_scale(a.group + "/" + a.name, a.name);
    put_meta(f, a.group + "/" + a.name, a.meta);
    axes[a.group + "/" + a.name] = &a;
  }
  for (const auto& c : rs.curves) put_curve(f, c, data_sets, axes);
  for (const auto& s : rs.scalars) {
    f.write_scalar(s.group, s.name, s.value);
    put_meta(f, s.group + "/" + s.name, s.meta);
  }
}

}  // namespace

void write_results_h5(const std::string& path, const measure::ResultSet& results,
                      const std::string& config_toml, const nlohmann::json& extra) {
  h5::File f(path);  // in memory; close() writes it atomically
  write_contents(f, results, config_toml, extra);
  f.close();
}

}  // namespace grangas
