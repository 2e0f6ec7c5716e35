// run/cooling_protocol.cpp — free cooling as a protocol of the one run driver (run/protocol.hpp):
// its replicas (run/cooling_replica), the meaning of their checkpoints, and what the pooled
// run writes: cooling.json (the replica's, or with R > 1 the ensemble's) and summary.json.
#include <fmt/format.h>

#include <cmath>
#include <fstream>

#include "core/byte_codec.hpp"
#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/build_info.hpp"
#include "run/cooling.hpp"
#include "run/cooling_replica.hpp"
#include "run/cooling_state.hpp"
#include "run/protocol.hpp"
#include "run/start_state.hpp"

namespace grangas {

namespace {

namespace fs = std::filesystem;

// summary.json of a cooling run: the status every run reports (so a sweep's table and its
// reruns treat every protocol alike) with cooling.json's theory and analysis and the report
// line; the series stay in cooling.json.
nlohmann::json cooling_summary(const Config& config, const RunPlan& plan,
                               const nlohmann::json& cooling, const std::string& failure,
                               const std::vector<ReplicaState>& reps, const std::string& report) {
  nlohmann::json j;
  j["protocol"] = "cooling";
  j["n_particles"] = plan.n;
  j["box_length"] = plan.box_length;
  j["volume_fraction"] = plan.volume_fraction;
  j["restitution"] = plan.restitution;
  j["seed"] = config.run.seed;
  j["replicas"] = reps.size();
  j["samples"] = cooling["series"]["time"].size();
  j["status"] = failure.empty() ? "ok" : "failed";
  j["provenance"] = build_info_json();
  if (!failure.empty()) j["error"] = failure;
  j["theory"] = cooling["theory"];
  j["analysis"] = cooling["analysis"];
  j["report"] = report;
  double wall = 0;
  for (const ReplicaState& r : reps) wall += r.wall_seconds;
  j["time"] = {{"wall_seconds", wall}};
  return j;
}

class CoolingProtocol final : public ProtocolDriver {
 public:
  std::vector<std::string> header(const Config& config, const RunPlan& plan) const override {
    return {fmt::format(
        "grangas run (cooling): N = {}, L = {:.6g}, nu = {:.6g}, e = {}, R = {}, start: {}", plan.n,
        plan.box_length, plan.volume_fraction, plan.restitution, config.run.replicas,
        config.system.initial.empty() ? "lattice + elastic equilibration" : config.system.initial)};
  }
  void check_start(const Config& config, const RunPlan& plan) const override {
    // A bad initial-state file is refused here (the overlap check of start_state).
    if (!config.system.initial.empty()) (void)start_state(config, plan, config.run.seed);
  }
  void resumable(Config& saved, const Config& now) const override {
    saved.output = now.output;
    saved.engine.threads = now.engine.threads;
  }
  void check_meaning(const ReplicaState& s, const Config& config, const RunPlan&,
                     uint32_t k) const override {
    Config saved = parse_config(s.config_toml);
    resumable(saved, config);
    // A checkpoint of another configuration is refused as such by the driver, not as nonsense.
    if (!(saved == config) || s.replica != k || s.replicas != uint32_t(config.run.replicas)) return;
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
  }
  ReplicaState run_replica(const ReplicaJob& job,
                           std::optional<LoadedCheckpoint> resume) const override {
    return run_cooling_replica(job, std::move(resume));
  }
  PoolOutcome pool(const Config& config, const RunPlan& plan, const std::vector<ReplicaState>& reps,
                   const fs::path& dir,
                   const std::function<void(const std::string&)>& log) const override {
    std::vector<std::vector<CoolingPoint>> series;
    std::string failure;
    PoolOutcome out;
    for (const ReplicaState& s : reps) {
      series.push_back(cooling_points(s, config));
      if (!s.failure.empty()) {
        failure += (failure.empty() ? "" : "; ") +
                   (reps.size() > 1 ? fmt::format("replica {}: ", s.replica) : std::string()) +
                   s.failure;
        out.exit_code = s.exit_code;
      }
    }
    // With R = 1 the replica's own cooling.json (its directory is the run's) is the run's.
    if (reps.size() > 1)
      write_file_atomic(dir / "cooling.json", cooling_ensemble_json(config, series, failure));
    const std::string report = cooling_report_line(dir / "cooling.json");
    log(report);
    std::ifstream in(dir / "cooling.json");
    out.summary = cooling_summary(config, plan, nlohmann::json::parse(in), failure, reps, report);
    write_file_atomic(dir / "summary.json", out.summary.dump(2) + "\n");
    return out;
  }
  double cost(const Config& config, uint32_t) const override {
    return double(config.system.n_particles) *
           (config.run.equilibration + config.run.cooling_collisions);
  }
  const char* units() const override { return "samples"; }
  std::pair<size_t, size_t> done_of(const ReplicaState& s, const Config& config) const override {
    const auto m = size_t(config.run.cooling_samples);
    return {s.protocol_state.empty() ? 0 : decode_cooling_progress(s.protocol_state, m).pts.size(),
            m};
  }
  std::string summary_text(const nlohmann::json& summary) const override {
    return summary.value("report", std::string()) + "\n";
  }
};

}  // namespace

const ProtocolDriver& cooling_protocol() {
  static const CoolingProtocol p;
  return p;
}

}  // namespace grangas
