// run/protocol.hpp — what differs between the protocols a run can follow (run.protocol:
// the paper's steady state, free cooling). The run driver (run/run.cpp) is one for all of
// them: locks, checkpoints found and checked, replicas on the pool or on MPI ranks, the
// interrupted line, the exit code. A protocol adds only its replica loop, the meaning of its
// checkpoints and what its pooled replicas write. A new protocol (a quench, a sheared state)
// is one more ProtocolDriver and one more Protocol value, not a copy of the driver.
#pragma once
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/config.hpp"
#include "io/protocol.hpp"
#include "run/checkpoint.hpp"
#include "run/plan.hpp"
#include "run/pool.hpp"
#include "run/replica.hpp"
#include "run/replica_state.hpp"

namespace grangas {

class ProtocolDriver {
 public:
  virtual ~ProtocolDriver() = default;
  // run.log's first lines of a fresh run.
  virtual std::vector<std::string> header(const Config& config, const RunPlan& plan) const = 0;
  // Refuses, before anything is written, what a fresh run would only find later.
  virtual void check_start(const Config&, const RunPlan&) const {}
  // `saved` (a checkpoint's configuration) with what this protocol lets a resume change set
  // to `now`'s (the output intervals and engine.threads for all; more for some).
  virtual void resumable(Config& saved, const Config& now) const = 0;
  // InputError if a checkpoint of this configuration does not make sense.
  virtual void check_meaning(const ReplicaState& s, const Config& config, const RunPlan& plan,
                             uint32_t replica) const = 0;
  // A loaded checkpoint brought to the configuration (a steady run's added data sets).
  virtual void adapt(ReplicaState&, const Config&) const {}
  // Runs replica job.replica from `resume` or from the start (run/replica.hpp's contract).
  virtual ReplicaState run_replica(const ReplicaJob& job,
                                   std::optional<LoadedCheckpoint> resume) const = 0;
  // Pools the finished replicas into the run directory's outputs; summary.json is always one.
  virtual PoolOutcome pool(const Config& config, const RunPlan& plan,
                           const std::vector<ReplicaState>& replicas,
                           const std::filesystem::path& dir,
                           const std::function<void(const std::string&)>& log) const = 0;
  // Relative cost of replica k (mpirun hands out the longest first).
  virtual double cost(const Config& config, uint32_t replica) const = 0;
  // What a replica has done of its whole, in units() ("data sets"): run.log's resume and
  // interrupt lines.
  virtual const char* units() const = 0;
  virtual std::pair<size_t, size_t> done_of(const ReplicaState& s, const Config& config) const = 0;
  // The terminal lines for a finished run's summary.json (may be empty).
  virtual std::string summary_text(const nlohmann::json& summary) const = 0;
};

// The drivers of the protocols (run/steady_protocol.cpp, run/cooling_protocol.cpp).
const ProtocolDriver& steady_protocol();
const ProtocolDriver& cooling_protocol();
const ProtocolDriver& protocol_driver(Protocol p);
inline const ProtocolDriver& protocol_driver(const Config& c) {
  return protocol_driver(protocol_of(c));
}

}  // namespace grangas
