// run/cooling.cpp — the free-cooling run (see cooling.hpp): its replicas (run/cooling_replica),
// their checkpoints checked and resumed, and the ensemble of R > 1 replicas.
#include "run/cooling.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>

#include "core/byte_codec.hpp"
#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/run_dir_lock.hpp"
#include "run/cooling_replica.hpp"
#include "run/cooling_state.hpp"
#include "run/plan.hpp"
#include "run/start_state.hpp"
#include "run/stop.hpp"

namespace grangas {

namespace {

namespace fs = std::filesystem;

// The checkpoint of replica k, if any, checked for meaning: this configuration (the output
// intervals may change on resume, and the engine threads), this replica, samples that decode.
std::optional<LoadedCheckpoint> load_cooling_replica(const Config& config, const fs::path& dir,
                                                     uint32_t k, std::vector<std::string>& warn) {
  const auto r = uint32_t(config.run.replicas);
  auto same_config = [&](const ReplicaState& s) {
    Config saved = parse_config(s.config_toml);
    saved.output = config.output;
    saved.engine.threads = config.engine.threads;
    return saved == config && s.replica == k && s.replicas == r;
  };
  auto meaning = [&](const ReplicaState& s) {
    if (!same_config(s)) return;  // refused below as another configuration, not as nonsense
    try {
      const CoolingProgress p =
          decode_cooling_progress(s.protocol_state, size_t(config.run.cooling_samples));
      const bool engine = s.phase == ReplicaPhase::Done || !s.engine_state.empty();
      if (!engine || !(std::isfinite(p.t_start) && p.t_start >= 0) ||
          (s.phase != ReplicaPhase::Equilibrating && !(p.t_start > 0)))
        throw InputError("fails the meaning checks: cooling start temperature or engine state");
    } catch (const codec::DecodeError& e) {
      throw InputError(std::string("fails the meaning checks: ") + e.what());
    }
  };
  std::optional<LoadedCheckpoint> c = load_checkpoint(replica_dir(dir, k, r), meaning);
  if (!c) return c;
  for (const std::string& w : c->warnings)
    warn.push_back("warning: " + w + "; using the previous checkpoint");
  if (!same_config(c->state))
    throw InputError(fmt::format("checkpoint '{}' belongs to another configuration than '{}'",
                                 c->file.string(), (dir / "config.toml").string()));
  return c;
}

}  // namespace

int run_cooling(const Config& config, const RunOptions& options) {
  const fs::path dir = options.out_dir;
  const RunPlan plan = make_plan(config);
  const auto r = uint32_t(config.run.replicas);
  // The caller (run/run.cpp) holds the run directory's lock, which covers its replicas'.
  // Everything that can refuse the run happens before the first byte is written.
  std::vector<std::string> warnings;
  std::vector<std::optional<LoadedCheckpoint>> resume(r);
  bool any = false;
  for (uint32_t k = 0; k < r; ++k) {
    resume[k] = load_cooling_replica(config, dir, k, warnings);
    any = any || resume[k].has_value();
  }
  // A bad initial-state file is refused here (the overlap check of start_state).
  if (!any && !config.system.initial.empty()) (void)start_state(config, plan, config.run.seed);
  prepare_run_dir(config, dir);
  std::ofstream logf(dir / "run.log", std::ios::app);
  auto log = [&](const std::string& s) {
    logf << s << '\n';
    logf.flush();
    if (!options.quiet) std::cerr << s << '\n';
  };
  if (!any)
    log(fmt::format(
        "grangas run (cooling): N = {}, L = {:.6g}, nu = {:.6g}, e = {}, R = {}, "
        "start: {}",
        plan.n, plan.box_length, plan.volume_fraction, plan.restitution, r,
        config.system.initial.empty() ? "lattice + elastic equilibration" : config.system.initial));
  for (const std::string& w : warnings) log(w);
  std::vector<ReplicaState> states;
  for (uint32_t k = 0; k < r; ++k) {
    const std::string prefix = r > 1 ? fmt::format("[replica {}] ", k) : std::string();
    if (resume[k] && resume[k]->state.phase != ReplicaPhase::Done)
      log(fmt::format("{}resuming from {}", prefix, resume[k]->file.filename().string()));
    const CoolingJob job{config, plan, k, replica_dir(dir, k, r),
                         [&, prefix](const std::string& s) { log(prefix + s); }};
    states.push_back(run_cooling_replica(job, std::move(resume[k])));
    if (states.back().phase != ReplicaPhase::Done) {
      log(
          fmt::format("interrupted by {} in replica {} of {}; checkpoint written; resume with: "
                      "grangas run --resume {}",
                      signal_name(stop_signal()), k + 1, r, dir.string()));
      if (options.quiet) std::cerr << "grangas: see " << (dir / "run.log").string() << '\n';
      return interrupted_exit_code(stop_signal());
    }
  }
  std::vector<std::vector<CoolingPoint>> reps;
  std::string failure;
  int exit_code = 0;
  for (const ReplicaState& s : states) {
    reps.push_back(cooling_points(s, config));
    if (!s.failure.empty()) {
      failure += (failure.empty() ? "" : "; ") +
                 (r > 1 ? fmt::format("replica {}: ", s.replica) : std::string()) + s.failure;
      exit_code = s.exit_code;
    }
  }
  if (r > 1) write_file_atomic(dir / "cooling.json", cooling_ensemble_json(config, reps, failure));
  log(cooling_report_line(dir / "cooling.json"));
  return exit_code;
}

}  // namespace grangas
