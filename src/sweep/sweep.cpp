// sweep/sweep.cpp — the sweep directory and the serial sweep (see sweep.hpp); the MPI one is
// in mpi_schedule.cpp.
#include "sweep/sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/progress.hpp"
#include "io/run_dir_lock.hpp"
#include "run/memory_estimate.hpp"
#include "run/plan_checks.hpp"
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

// The `jobs` hungriest points run at once, each with its replicas at once (as run_dir shares
// the cores, with the engine threads the worker below gives it): their sum must fit.
void check_sweep_memory(const SweepSpec& spec, int jobs) {
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const size_t at_once = std::clamp<size_t>(size_t(std::max(1, jobs)), 1, spec.points.size());
  std::vector<std::pair<double, std::string>> need;
  for (const SweepPoint& pt : spec.points) {
    if (pt.method != Method::md) continue;  // the engine's model (run/memory_estimate.hpp)
    const int engine_threads =
        at_once > 1 && pt.config.engine.threads == 0 ? int(std::max<size_t>(1, hw / at_once)) : 0;
    const RunCheckOptions o = run_check_options(pt.config, 0, engine_threads);
    const MemoryEstimate m =
        estimate_memory(pt.config, make_plan(pt.config), o.replicas_at_once, o.engine_threads);
    need.emplace_back(m.total, pt.name);
  }
  std::sort(need.begin(), need.end(), std::greater<>());
  double total = 0;
  if (need.empty()) return;
  for (size_t k = 0; k < at_once && k < need.size(); ++k) total += need[k].first;
  const MachineMemory have = machine_memory();
  if (have.available <= 0 || total <= have.available) return;
  throw InputError(fmt::format(
      "the sweep needs about {} of memory ({} point{} at once, the largest '{}' {}) but this "
      "machine has {} ({}): run fewer points at once (-j) or make the points smaller",
      format_bytes(total), at_once, at_once > 1 ? "s" : "", need[0].second,
      format_bytes(need[0].first), format_bytes(have.available), have.source));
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

// Points in sweep order on `jobs` threads (each takes the next pending point). The engines
// share the cores: a point whose config leaves engine.threads at 0 gets cores / jobs. One
// overall line (Progress: fraction of the points done, rate, ETA) counts running points by
// the fraction their replicas report.
int run_sweep(const SweepSpec& spec, const SweepOptions& options) {
  if (mpi_launched()) return run_sweep_mpi(spec, options);
  check_sweep_memory(spec, options.jobs);
  // One sweep per directory: a second one would run the same points and record them failed.
  const RunDirLock lock(options.out_dir);
  std::vector<PointOutcome> rows = open_sweep_dir(spec, options.out_dir);
  std::vector<size_t> todo;
  for (size_t p = 0; p < rows.size(); ++p)
    if (rows[p].status != "ok") todo.push_back(p);  // a failed point is tried again
  size_t done = rows.size() - todo.size();
  const unsigned jobs = unsigned(
      std::clamp<size_t>(size_t(std::max(1, options.jobs)), 1, std::max<size_t>(1, todo.size())));
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  std::mutex mu;
  std::vector<double> running(rows.size(), 0.0);  // fraction done of each running point
  Progress bar("grangas sweep", double(rows.size()), 5.0, options.quiet || jobs == 1);
  auto report = [&] {  // under mu
    double sum = double(done);
    for (double f : running) sum += f;
    bar.update(sum, fmt::format("{} of {} points done", done, rows.size()));
  };
  std::atomic<size_t> next{0};
  bool stopped = false;
  auto worker = [&] {
    for (size_t q = next++; q < todo.size(); q = next++) {
      const size_t p = todo[q];
      {
        std::lock_guard<std::mutex> lock(mu);
        if (stopped || stop_signal() != 0) return;
      }
      const SweepPoint& pt = spec.points[p];
      const int engine_threads =
          jobs > 1 && pt.config.engine.threads == 0 ? int(std::max(1u, hw / jobs)) : 0;
      const fs::path dir = fs::path(options.out_dir) / pt.name;
      PointOutcome o = pt.method == Method::dsmc
                           ? run_dsmc_point(pt.config, dir)
                           : run_point(pt.config, dir, engine_threads, [&, p](double f) {
                               std::lock_guard<std::mutex> lock(mu);
                               running[p] = f;
                               report();
                             });
      std::lock_guard<std::mutex> lock(mu);
      running[p] = 0;
      if (o.status == "interrupted") {
        o.status = "pending";
        rows[p] = o;
        stopped = true;
        return;
      }
      rows[p] = o;
      ++done;
      try {
        write_sweep_table(options.out_dir, spec, rows);
      } catch (const std::exception&) {
        // A table that cannot be written now (a full disk, say): the points go on (each keeps
        // its own state); the table is written again at the end, and that failure is the
        // sweep's one line.
      }
      if (!options.quiet) std::cerr << point_line(pt.name, rows[p], done, rows.size()) << '\n';
      report();
    }
  };
  if (jobs <= 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < jobs; ++t) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();
  }
  bar.finish();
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
