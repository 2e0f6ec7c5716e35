// run/run.cpp — the one run driver, for every protocol (run/protocol.hpp): config -> replicas
// -> pooled outputs (config.toml, run.log, checkpoints, summary.json and the protocol's files),
// all written atomically into the run directory. Replicas run on threads (or on mpirun's
// ranks through run_replica_in); each checkpoints itself, so a run resumes replica by replica.
#include "run/run.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <system_error>
#include <thread>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/progress.hpp"
#include "io/run_dir_lock.hpp"
#include "run/allocator.hpp"
#include "run/checkpoint.hpp"
#include "run/extend.hpp"
#include "run/plan.hpp"
#include "run/plan_checks.hpp"
#include "run/protocol.hpp"
#include "run/replica.hpp"
#include "run/stop.hpp"

namespace grangas {

namespace {

namespace fs = std::filesystem;

// run.log, shared by the replicas of this process (one line at a time). Opened with O_NOFOLLOW
// at every start, so a link put in place of run.log after the lock was taken is refused, not
// followed; a line that cannot be written (a full disk) is dropped, as the checkpoints matter.
class RunLog {
 public:
  RunLog(const fs::path& file, bool echo) : echo_(echo) {
    fd_ = ::open(file.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd_ < 0 && errno == ELOOP)
      throw InputError(
          fmt::format("'{}' is a symbolic link; grangas writes no file through a "
                      "link (remove it)",
                      file.string()));
    if (fd_ < 0)
      throw std::system_error(errno, std::generic_category(), "cannot open " + file.string());
  }
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;
  ~RunLog() { ::close(fd_); }
  void operator()(const std::string& line) {
    std::lock_guard<std::mutex> lock(mu_);
    const std::string text = line + '\n';
    for (size_t off = 0; off < text.size();) {
      const ssize_t n = ::write(fd_, text.data() + off, text.size() - off);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      off += size_t(n);
    }
    if (echo_) std::cerr << line << '\n';
  }

 private:
  std::mutex mu_;
  int fd_ = -1;
  bool echo_;
};

void log_header(RunLog& log, const Config& config, const RunPlan& plan) {
  for (const std::string& line : protocol_driver(config).header(config, plan)) log(line);
}

// The replica's newest intact checkpoint, checked against the run's configuration; lines
// about refused files are added to `warnings` (written to run.log once nothing can fail).
std::optional<LoadedCheckpoint> load_replica(const Config& config, const fs::path& dir, uint32_t k,
                                             std::vector<std::string>& warnings,
                                             bool previous_only = false) {
  const ProtocolDriver& proto = protocol_driver(config);
  const auto r = uint32_t(config.run.replicas);
  const RunPlan plan = make_plan(config);
  auto meaning = [&](const ReplicaState& s) { proto.check_meaning(s, config, plan, k); };
  std::optional<LoadedCheckpoint> c =
      load_checkpoint(replica_dir(dir, k, r), meaning, previous_only);
  if (!c) return c;
  for (const std::string& w : c->warnings)
    warnings.push_back("warning: " + w + "; using the previous checkpoint");
  Config saved = parse_config(c->state.config_toml);
  proto.resumable(saved, config);
  if (!(saved == config) || c->state.replica != k || c->state.replicas != r)
    throw InputError(fmt::format("checkpoint '{}' belongs to another configuration than '{}'",
                                 c->file.string(), (dir / "config.toml").string()));
  proto.adapt(c->state, config);
  return c;
}

ReplicaJob make_job(const Config& config, const RunPlan& plan, const fs::path& dir, uint32_t k,
                    RunLog& log, std::function<void(double, const std::string&)> progress,
                    unsigned engine_threads) {
  const auto r = uint32_t(config.run.replicas);
  const std::string prefix = r > 1 ? fmt::format("[replica {}] ", k) : std::string();
  return ReplicaJob{config,
                    plan,
                    k,
                    replica_dir(dir, k, r),
                    [&log, prefix](const std::string& s) { log(prefix + s); },
                    std::move(progress),
                    engine_threads};
}

// The protocol's replica from `resume`, falling back to the previous checkpoint if the state
// it gave is stuck (run/checkpoint.hpp: run_with_fallback).
ReplicaState run_replica_safely(const Config& config, const fs::path& dir, uint32_t k,
                                const ReplicaJob& job, std::optional<LoadedCheckpoint> resume) {
  const ProtocolDriver& proto = protocol_driver(config);
  auto previous = [&] {
    std::vector<std::string> ignored;  // the files refused on the way are known already
    return load_replica(config, dir, k, ignored, true);
  };
  return run_with_fallback(
      std::move(resume), previous,
      [&](std::optional<LoadedCheckpoint> c) { return proto.run_replica(job, std::move(c)); },
      job.log);
}

void report_stop(RunLog& log, const Config& config, const fs::path& dir,
                 const std::vector<ReplicaState>& reps) {
  const ProtocolDriver& proto = protocol_driver(config);
  size_t done = 0, total = 0;
  for (const ReplicaState& r : reps) {
    const auto [d, t] = proto.done_of(r, config);
    done += d;
    total += t;
  }
  log(fmt::format(
      "interrupted by {} after {} of {} {}; checkpoint written; resume with: grangas run "
      "--resume {}",
      signal_name(stop_signal()), done, total, proto.units(), dir.string()));
}

// Runs every replica not yet done, on up to `threads` threads, and returns their states.
std::vector<ReplicaState> run_replicas(const Config& config, const RunPlan& plan,
                                       const fs::path& dir, const RunOptions& options, RunLog& log,
                                       std::vector<std::optional<LoadedCheckpoint>> resume) {
  const ProtocolDriver& proto = protocol_driver(config);
  const auto r = uint32_t(config.run.replicas);
  for (uint32_t k = 0; k < r; ++k) {
    if (!resume[k] || resume[k]->state.phase == ReplicaPhase::Done) continue;
    const auto [done, total] = proto.done_of(resume[k]->state, config);
    log(fmt::format("{}resuming from {} ({} of {} {} done)",
                    r > 1 ? fmt::format("[replica {}] ", k) : std::string(),
                    resume[k]->file.filename().string(), done, total, proto.units()));
  }

  std::vector<double> frac(r, 0.0);
  std::mutex mu;
  Progress bar("grangas", double(r), config.output.progress_seconds, options.quiet);
  auto progress_of = [&](uint32_t k) {
    return [&, k](double f, const std::string& status) {
      std::lock_guard<std::mutex> lock(mu);
      frac[k] = f;
      double sum = 0;
      for (double x : frac) sum += x;
      bar.update(sum, status);
      if (options.progress) options.progress(sum, double(r), status);
    };
  };
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const unsigned threads = std::min<unsigned>(r, options.threads > 0 ? options.threads : hw);
  // The cores are shared by the replicas that run at once (engine.threads = 0).
  const unsigned engine_threads = options.engine_threads > 0  ? unsigned(options.engine_threads)
                                  : config.engine.threads > 0 ? unsigned(config.engine.threads)
                                                              : std::max(1u, hw / threads);
  std::vector<ReplicaState> states(r);
  std::vector<std::exception_ptr> errors(r);
  std::atomic<uint32_t> next{0};
  auto worker = [&] {
    for (uint32_t k = next++; k < r; k = next++) {
      try {
        states[k] = run_replica_safely(
            config, dir, k, make_job(config, plan, dir, k, log, progress_of(k), engine_threads),
            std::move(resume[k]));
      } catch (...) {
        errors[k] = std::current_exception();
      }
    }
  };
  if (threads <= 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();
  }
  bool all_done = true;
  for (const ReplicaState& st : states) all_done = all_done && st.phase == ReplicaPhase::Done;
  bool failed = false;
  for (const std::exception_ptr& e : errors) failed = failed || bool(e);
  if (all_done && !failed)
    bar.finish();
  else
    bar.interrupt(failed ? "failed" : "interrupted");  // never "done"
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  return states;
}

int run_dir(const Config& config, const RunOptions& options) {
  use_run_allocator_settings();
  const ProtocolDriver& proto = protocol_driver(config);
  const fs::path dir = options.out_dir;
  // The one validation of run, --dry-run and sweeps (run/plan_checks.hpp), before any file.
  const RunPlan plan =
      validate_run(config, run_check_options(config, options.threads, options.engine_threads));
  // One process per run directory. Its replicas' directories are this process's too (mpirun
  // ranks hold the run directory shared, so none is at work): no descriptor per replica.
  const auto r = uint32_t(config.run.replicas);
  RunDirLock lock(dir);
  for (uint32_t k = 0; r > 1 && k < r; ++k) remove_stale_temporaries(replica_dir(dir, k, r));
  // Everything that can refuse the run happens before the first byte is written.
  std::vector<std::string> warnings;
  std::vector<std::optional<LoadedCheckpoint>> resume(uint32_t(config.run.replicas));
  bool any = false;
  for (uint32_t k = 0; k < resume.size(); ++k) {
    resume[k] = load_replica(config, dir, k, warnings);
    any = any || resume[k].has_value();
  }
  if (!any) proto.check_start(config, plan);
  prepare_run_dir(config, dir);
  RunLog log(dir / "run.log", !options.quiet);
  if (!any) log_header(log, config, plan);
  for (const std::string& w : warnings) log(w);
  const std::vector<ReplicaState> reps =
      run_replicas(config, plan, dir, options, log, std::move(resume));
  for (const ReplicaState& s : reps) {
    if (s.phase != ReplicaPhase::Done) {
      report_stop(log, config, dir, reps);
      if (options.quiet) std::cerr << "grangas: see " << (dir / "run.log").string() << '\n';
      return interrupted_exit_code(stop_signal());
    }
  }
  const PoolOutcome out =
      proto.pool(config, plan, reps, dir, [&](const std::string& s) { log(s); });
  if (options.print_summary && !options.quiet) std::cout << proto.summary_text(out.summary);
  return out.exit_code;
}

}  // namespace

Config load_run_config(const fs::path& dir) {
  const fs::path file = dir / "config.toml";
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(fmt::format("--resume '{}' is not a directory", dir.string()));
  if (!fs::exists(file, ec))
    throw InputError(fmt::format("--resume '{}' holds no run (no config.toml)", dir.string()));
  return load_config_file(file.string());
}

void prepare_run_dir(const Config& config, const fs::path& dir) {
  fs::create_directories(dir);
  const fs::path file = dir / "config.toml";
  std::error_code ec;
  if (!fs::exists(file, ec)) write_file_atomic(file, to_toml(config));
}

int run_simulation(const Config& config, const RunOptions& options) {
  const fs::path dir = options.out_dir;
  std::error_code ec;
  // A fresh run: a config.toml left in DIR is the one being run (a prepared point).
  if (fs::exists(dir / "config.toml", ec)) {
    if (!(load_run_config(dir) == config))
      throw InputError(
          fmt::format("'{}' holds another configuration", (dir / "config.toml").string()));
  }
  return run_dir(config, options);
}

int resume_simulation(const RunOptions& options) {
  return run_dir(load_run_config(options.out_dir), options);
}

int extend_simulation(const RunOptions& options, const std::vector<std::string>& overrides) {
  const fs::path dir = options.out_dir;
  load_run_config(dir);  // the usual refusals first (no directory, no config.toml)
  const Config config = extended_config(dir, overrides);
  // Every replica's checkpoint must accept the new count before config.toml changes.
  std::vector<std::string> warnings;
  for (uint32_t k = 0; k < uint32_t(config.run.replicas); ++k)
    load_replica(config, dir, k, warnings);
  write_file_atomic(dir / "config.toml", to_toml(config));
  return run_dir(config, options);
}

ReplicaState run_replica_in(const Config& config, const fs::path& dir, uint32_t replica,
                            bool quiet) {
  use_run_allocator_settings();
  const ProtocolDriver& proto = protocol_driver(config);
  const RunPlan plan = make_plan(config);
  // mpirun ranks share the run directory (held shared, so that no `run --resume` enters): each
  // locks the directory of its replica.
  const auto r = uint32_t(config.run.replicas);
  std::optional<RunDirLock> shared;
  if (r > 1) shared.emplace(dir, RunDirLock::Mode::Shared);
  const RunDirLock lock(replica_dir(dir, replica, r));
  prepare_run_dir(config, dir);
  std::vector<std::string> warnings;
  std::optional<LoadedCheckpoint> resume = load_replica(config, dir, replica, warnings);
  if (!resume) proto.check_start(config, plan);
  RunLog log(dir / "run.log", !quiet);
  if (replica == 0 && !resume) log_header(log, config, plan);
  for (const std::string& w : warnings) log(w);
  // One process per core under a launcher: all cores only when engine.threads asks for them.
  const unsigned engine_threads = config.engine.threads > 0 ? unsigned(config.engine.threads) : 1;
  return run_replica_safely(
      config, dir, replica,
      make_job(
          config, plan, dir, replica, log, [](double, const std::string&) {}, engine_threads),
      std::move(resume));
}

PoolOutcome finish_run(const Config& config, const fs::path& dir, bool quiet) {
  const RunPlan plan = make_plan(config);
  const RunDirLock lock(dir);
  RunLog log(dir / "run.log", !quiet);
  std::vector<ReplicaState> reps;
  std::vector<std::string> warnings;
  for (uint32_t k = 0; k < uint32_t(config.run.replicas); ++k) {
    std::optional<LoadedCheckpoint> c = load_replica(config, dir, k, warnings);
    if (!c || c->state.phase != ReplicaPhase::Done)
      throw std::runtime_error(fmt::format("replica {} of '{}' has not finished", k, dir.string()));
    reps.push_back(std::move(c->state));
  }
  return protocol_driver(config).pool(config, plan, reps, dir,
                                      [&](const std::string& s) { log(s); });
}

void append_run_log(const fs::path& dir, const std::string& line) {
  RunLog(dir / "run.log", false)(line);
}

}  // namespace grangas
