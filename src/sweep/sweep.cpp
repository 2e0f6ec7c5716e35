// sweep/sweep.cpp — the sweep directory and the serial sweep (see sweep.hpp); the MPI one is
// in mpi_schedule.cpp.
#include "sweep/sweep.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "run/stop.hpp"
#include "sweep/mpi_run.hpp"
#include "sweep/sweep_table.hpp"

namespace grangas {

namespace fs = std::filesystem;

void check_sweep_dir(const SweepSpec& spec, const std::string& out_dir) {
  std::error_code ec;
  if (!fs::exists(out_dir, ec)) return;
  if (!fs::is_directory(out_dir, ec))
    throw InputError(fmt::format("--out '{}' exists and is not a directory", out_dir));
  const fs::path saved = fs::path(out_dir) / "sweep.toml";
  if (fs::exists(saved, ec)) {
    std::ifstream in(saved, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    if (s.str() != spec.text)
      throw InputError(fmt::format(
          "--out '{}' holds another sweep (its sweep.toml differs); choose another directory",
          out_dir));
    return;
  }
  if (!fs::is_empty(out_dir, ec))
    throw InputError(fmt::format(
        "--out '{}' is not empty and holds no sweep; choose another directory", out_dir));
}

std::vector<PointOutcome> open_sweep_dir(const SweepSpec& spec, const std::string& out_dir) {
  fs::create_directories(out_dir);
  const fs::path saved = fs::path(out_dir) / "sweep.toml";
  std::error_code ec;
  if (!fs::exists(saved, ec)) write_file_atomic(saved, spec.text);
  std::vector<PointOutcome> rows(spec.points.size());
  for (size_t p = 0; p < rows.size(); ++p)
    if (auto o = finished_outcome(fs::path(out_dir) / spec.points[p].name)) rows[p] = *o;
  write_sweep_table(out_dir, spec, rows);
  return rows;
}

int sweep_exit_code(const std::vector<PointOutcome>& rows) {
  for (const PointOutcome& r : rows)
    if (r.status == "interrupted" || r.status == "pending")
      return stop_signal() ? interrupted_exit_code(stop_signal()) : kExitFailure;
  for (const PointOutcome& r : rows)
    if (r.status != "ok") return kExitFailure;
  return kExitOk;
}

std::string point_line(const std::string& name, const PointOutcome& o, size_t done, size_t total) {
  std::string s = fmt::format("grangas sweep: [{}/{}] {}: {}", done, total, name, o.status);
  if (o.status == "ok" && o.summary.contains("temperature"))
    s += fmt::format(", T = {:.5f} +- {:.5f}", o.summary["temperature"].value("mean", 0.0),
                     o.summary["temperature"].value("std", 0.0));
  if (!o.error.empty()) s += fmt::format(" (exit {}: {})", o.exit_code, o.error);
  return s;
}

int run_sweep(const SweepSpec& spec, const SweepOptions& options) {
  if (mpi_launched()) return run_sweep_mpi(spec, options);
  std::vector<PointOutcome> rows = open_sweep_dir(spec, options.out_dir);
  size_t done = 0;
  for (const PointOutcome& r : rows) done += r.status != "pending";
  for (size_t p = 0; p < rows.size(); ++p) {
    if (rows[p].status != "pending") continue;
    if (stop_signal() != 0) break;
    const SweepPoint& pt = spec.points[p];
    rows[p] = run_point(pt.config, fs::path(options.out_dir) / pt.name);
    if (rows[p].status == "interrupted") {
      rows[p].status = "pending";
      break;
    }
    ++done;
    write_sweep_table(options.out_dir, spec, rows);
    if (!options.quiet) std::cerr << point_line(pt.name, rows[p], done, rows.size()) << '\n';
  }
  write_sweep_table(options.out_dir, spec, rows);
  const int code = sweep_exit_code(rows);
  if (code >= 128)
    std::cerr << fmt::format(
        "grangas sweep: interrupted by {}; checkpoints written; continue with "
        "the same 'grangas sweep SWEEP.toml --out {}'\n",
        signal_name(stop_signal()), options.out_dir);
  return code;
}

}  // namespace grangas
