// run/pool.cpp — pooled summary and results of a run's replicas (see pool.hpp).
#include "run/pool.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "io/atomic_file.hpp"
#include "io/results_h5.hpp"
#include "measure/blocking.hpp"
#include "measure/sampler.hpp"
#include "run/mixture.hpp"
#include "run/species_summary.hpp"
#include "run/summary.hpp"
#include "run/thermo_results.hpp"

namespace grangas {

namespace {

EngineStats add(EngineStats a, const EngineStats& b) {
  a.collisions += b.collisions;
  a.guarded_collisions += b.guarded_collisions;
  a.tc_elastic += b.tc_elastic;
  for (int k = 0; k < kSpeedBins; ++k) a.approach_speed[k] += b.approach_speed[k];
  a.cell_crossings += b.cell_crossings;
  a.stale_events += b.stale_events;
  a.kicks += b.kicks;
  a.kick_events += b.kick_events;
  a.rebuilds += b.rebuilds;
  a.injected_energy += b.injected_energy;
  a.dissipated_energy += b.dissipated_energy;
  a.virial += b.virial;
  a.ke_integral += b.ke_integral;
  return a;
}

// One equilibration entry for R replicas: mean F and T, largest drift, steady if all are.
EquilibrationResult pooled_eq(const std::vector<ReplicaState>& reps) {
  if (reps.size() == 1) return reps[0].eq.result;
  EquilibrationResult e;
  e.steady = true;
  for (const ReplicaState& r : reps) {
    e.strength += r.eq.result.strength / reps.size();
    e.temperature += r.eq.result.temperature / reps.size();
    e.drift = std::max(e.drift, r.eq.result.drift);
    e.drift_allowed = r.eq.result.drift_allowed;
    e.steady = e.steady && r.eq.result.steady;
    e.stages = std::max(e.stages, r.eq.result.stages);
  }
  return e;
}

nlohmann::json replica_entry(const ReplicaState& r) {
  std::vector<double> t;
  for (const Thermo& s : r.sets) t.push_back(s.temperature);
  const MeanStd m = mean_std(t);
  nlohmann::json j = {{"replica", r.replica},
                      {"seed", r.seed},
                      {"samples", r.sets.size()},
                      {"noise_strength", r.eq.result.strength},
                      {"steady", r.eq.result.steady},
                      {"temperature", {{"mean", m.mean}, {"std", m.std}}},
                      {"status", r.failure.empty() ? "ok" : "failed"}};
  if (!r.failure.empty()) j["error"] = r.failure;
  return j;
}

}  // namespace

PoolOutcome pool_replicas(const Config& config, const RunPlan& plan,
                          const std::vector<ReplicaState>& reps, const std::filesystem::path& dir,
                          const std::function<void(const std::string&)>& log) {
  // Concatenate in replica order: the pooled sampler replays the rows exactly as if one
  // sampler had seen replica 0's data sets, then replica 1's, ...
  measure::SamplerState pooled;
  std::vector<Thermo> sets;
  EngineStats start, end;
  double measured = 0, wall = 0;
  std::string failure;
  int exit_code = 0;
  for (const ReplicaState& r : reps) {
    if (pooled.curves.empty()) {
      pooled = r.sampler;
    } else {
      for (size_t k = 0; k < pooled.curves.size() && k < r.sampler.curves.size(); ++k)
        pooled.curves[k].insert(pooled.curves[k].end(), r.sampler.curves[k].begin(),
                                r.sampler.curves[k].end());
      for (size_t b = 0; b < pooled.pooled_counts.size() && b < r.sampler.pooled_counts.size(); ++b)
        pooled.pooled_counts[b] += r.sampler.pooled_counts[b];
      pooled.pooled_total += r.sampler.pooled_total;
    }
    sets.insert(sets.end(), r.sets.begin(), r.sets.end());
    // A replica that collapsed before measuring contributes no events and no time.
    start = add(start, r.sets.empty() ? r.stats : r.start);
    end = add(end, r.stats);
    measured += r.sets.empty() ? 0.0 : r.time - r.t_start;
    wall += r.wall_seconds;
    if (!r.failure.empty() && failure.empty()) {
      failure = reps.size() > 1 ? fmt::format("replica {}: {}", r.replica, r.failure) : r.failure;
      exit_code = r.exit_code;
    }
  }
  measure::Sampler sampler(config.measure, plan.box_length, species_spec(config));
  sampler.restore(pooled);
  const EquilibrationResult eq = pooled_eq(reps);
  SummaryInputs in{config, plan, eq, sets, start, end, measured, wall, failure};
  nlohmann::json summary = make_summary(in);
  if (reps.size() > 1) {
    summary["replicas"] = nlohmann::json::array();
    for (const ReplicaState& r : reps) summary["replicas"].push_back(replica_entry(r));
  }
  const std::string config_text = to_toml(config);
  if (sampler.data_sets() > 0) {
    // The run's own thermodynamics take precedence; the sampler adds its measurements.
    const nlohmann::json measured_json = sampler.summary_json();
    for (const auto& [key, value] : measured_json.items())
      if (!summary.contains(key)) summary[key] = value;
  }
  add_species_summary(summary, config, plan, plan.forced ? eq.strength : 0.0);
  for (const std::string& w : measure::blocking_warnings(summary)) summary["warnings"].push_back(w);
  for (const auto& w : summary["warnings"]) log(w.get<std::string>());
  if (sampler.data_sets() > 0) {
    measure::ResultSet rs = sampler.results();
    add_thermo_results(rs, sets);
    write_results_h5((dir / "results.h5").string(), rs, config_text, run_scalars(summary));
  }
  write_file_atomic(dir / "summary.json", summary.dump(2) + "\n");
  log(fmt::format("wrote {}", (dir / "summary.json").string()));
  return {summary, exit_code};
}

}  // namespace grangas
