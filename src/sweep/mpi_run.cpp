// sweep/mpi_run.cpp — `grangas run` and `grangas sweep` under mpirun (see mpi_run.hpp).
#include "sweep/mpi_run.hpp"

#include <fmt/format.h>

#include <iostream>
#include <optional>

#include "io/run_dir_lock.hpp"
#include "run/protocol.hpp"
#include "run/run.hpp"
#include "run/stop.hpp"
#include "sweep/mpi_schedule.hpp"
#include "sweep/point_run.hpp"
#include "sweep/sweep_table.hpp"

namespace grangas {

namespace {

namespace fs = std::filesystem;

// Runs body on every rank; an error on any rank is printed and ends all ranks (a rank that
// simply returned would leave the others waiting for it) with the exit code the serial
// command gives for it (2 for bad input such as a locked directory; mpirun passes it on).
template <class F>
int guarded(MpiTransport& t, F body) {
  try {
    return body();
  } catch (const std::exception& e) {
    std::cerr << fmt::format("grangas: error: rank {}: {}\n", t.rank(), e.what());
    t.abort(exit_code_of(e));
  }
}

}  // namespace

bool mpi_launched() {
  return launcher_world_size() > 1;
}

int run_replicas_mpi(const Config& config, const RunOptions& options) {
  MpiTransport t;
  install_stop_handlers();  // after MPI_Init, which may install handlers of its own
  return guarded(t, [&] {
    const std::vector<ScheduledRun> runs = {{options.out_dir, config, false}};
    PointOutcome outcome;
    if (t.rank() == 0) prepare_run_dir(config, options.out_dir);
    const int sig = schedule_runs(t, runs, [&](size_t, const PointOutcome& o) { outcome = o; });
    if (t.rank() != 0) return sig ? interrupted_exit_code(sig) : kExitOk;
    if (sig != 0 && outcome.status == "pending") {
      const std::string line = fmt::format(
          "interrupted by {}; checkpoints written; resume with: mpirun ... grangas run "
          "--resume {}",
          signal_name(sig), options.out_dir);
      append_run_log(options.out_dir, line);  // its last line, as a serial run's says
      std::cerr << "grangas: " << line << '\n';
      return interrupted_exit_code(sig);
    }
    if (outcome.status == "ok" && options.print_summary && !options.quiet)
      std::cout << protocol_driver(config).summary_text(outcome.summary);
    if (!outcome.error.empty()) std::cerr << "grangas: error: " << outcome.error << '\n';
    return outcome.exit_code;
  });
}

int run_sweep_mpi(const SweepSpec& spec, const SweepOptions& options) {
  MpiTransport t;
  install_stop_handlers();
  return guarded(t, [&] {
    std::vector<PointOutcome> rows;
    std::optional<RunDirLock> lock;  // rank 0 holds the sweep directory for all ranks
    if (t.rank() == 0) lock.emplace(options.out_dir);
    if (t.rank() == 0) rows = open_sweep_dir(spec, options.out_dir);
    // The MD points' replicas are shared out; DSMC points (one short solver run each, no
    // replicas) are left out of the schedule and run by rank 0 once it is done.
    std::vector<ScheduledRun> runs;
    for (size_t p = 0; p < spec.points.size(); ++p)
      runs.push_back({fs::path(options.out_dir) / spec.points[p].name, spec.points[p].config,
                      spec.points[p].method == Method::dsmc ||
                          (t.rank() == 0 && rows[p].status == "ok")});  // failed: tried again
    size_t done = 0;
    for (const PointOutcome& r : rows) done += r.status == "ok";
    auto finished = [&](size_t i, const PointOutcome& o) {
      rows[i] = o;
      write_sweep_table(options.out_dir, spec, rows);
      if (!options.quiet)
        std::cerr << point_line(spec.points[i].name, o, ++done, rows.size()) << '\n';
    };
    int sig = schedule_runs(t, runs, finished);
    if (t.rank() != 0) return sig ? interrupted_exit_code(sig) : kExitOk;
    for (size_t p = 0; p < spec.points.size() && sig == 0; ++p)
      if (spec.points[p].method == Method::dsmc && rows[p].status != "ok") {
        finished(p, run_dsmc_point(spec.points[p].config,
                                   fs::path(options.out_dir) / spec.points[p].name));
        sig = stop_signal();
      }
    write_sweep_table(options.out_dir, spec, rows);
    const int code = sweep_exit_code(rows);
    if (code >= 128)
      std::cerr << fmt::format(
          "grangas sweep: interrupted by {}; checkpoints written; continue "
          "with the same command\n",
          signal_name(sig));
    return code;
  });
}

}  // namespace grangas
