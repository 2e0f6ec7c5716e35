// run/steady_protocol.cpp — the paper's steady state as a protocol of the one run driver
// (run/protocol.hpp): equilibration and data sets (run/replica.hpp), checkpoints checked by
// run/checkpoint_checks.hpp, summary.json and results.h5 pooled by run/pool.hpp.
#include <fmt/format.h>

#include "run/checkpoint_checks.hpp"
#include "run/extend.hpp"
#include "run/protocol.hpp"
#include "run/summary.hpp"

namespace grangas {

namespace {

namespace fs = std::filesystem;

class SteadyProtocol final : public ProtocolDriver {
 public:
  std::vector<std::string> header(const Config& config, const RunPlan& plan) const override {
    std::vector<std::string> lines = {
        fmt::format("grangas run: N = {}, L = {:.6g}, nu = {:.6g}, e = {}, seed = {}{}", plan.n,
                    plan.box_length, plan.volume_fraction, plan.restitution, config.run.seed,
                    config.run.replicas > 1 ? fmt::format(", {} replicas", config.run.replicas)
                                            : std::string()),
        fmt::format(
            "time unit: Enskog mean collision time tau = {:.6g}; F = {:.6g}; dtbar = {:.4g} tau",
            plan.collision_time, plan.strength, config.forcing.kick_interval)};
    if (!plan.note.empty()) lines.push_back("note: " + plan.note);
    return lines;
  }
  void resumable(Config& saved, const Config& now) const override {
    saved.output = now.output;  // checkpoint and progress intervals may change on resume
    saved.run.data_sets = now.run.data_sets;    // and the data sets may grow (run/extend.hpp)
    saved.engine.threads = now.engine.threads;  // so may the thread count (same results)
  }
  void check_meaning(const ReplicaState& s, const Config& config, const RunPlan&,
                     uint32_t k) const override {
    // A checkpoint of another configuration is refused as such by the driver, not as nonsense.
    Config saved = parse_config(s.config_toml);
    Config resumed = saved;
    resumable(resumed, config);
    if (!(resumed == config)) return;
    // Checked against its own run (an extended run's checkpoints hold fewer data sets than the
    // config now asks for; the driver extends them after the checks).
    saved.output = config.output;
    saved.engine.threads = config.engine.threads;
    check_checkpoint_meaning(s, saved, make_plan(saved), k);
  }
  void adapt(ReplicaState& s, const Config& config) const override {
    extend_replica_state(s, config);
  }
  ReplicaState run_replica(const ReplicaJob& job,
                           std::optional<LoadedCheckpoint> resume) const override {
    return grangas::run_replica(job, std::move(resume));
  }
  PoolOutcome pool(const Config& config, const RunPlan& plan, const std::vector<ReplicaState>& reps,
                   const fs::path& dir,
                   const std::function<void(const std::string&)>& log) const override {
    return pool_replicas(config, plan, reps, dir, log);
  }
  double cost(const Config& c, uint32_t k) const override {
    const auto r = uint32_t(c.run.replicas);
    const double sets = replica_data_sets(uint32_t(c.run.data_sets), k, r);
    return double(c.system.n_particles) * (c.run.equilibration + sets * c.run.data_set_interval);
  }
  const char* units() const override { return "data sets"; }
  std::pair<size_t, size_t> done_of(const ReplicaState& s, const Config&) const override {
    return {s.sets.size(), s.data_sets};
  }
  std::string summary_text(const nlohmann::json& summary) const override {
    return grangas::summary_text(summary);
  }
};

}  // namespace

const ProtocolDriver& steady_protocol() {
  static const SteadyProtocol p;
  return p;
}

}  // namespace grangas
