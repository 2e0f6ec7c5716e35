// run/replica_session.hpp — what every protocol's replica loop shares: its checkpoint file
// and when to write it, the wall-clock wake-ups inside an interval, stops, progress and the
// collapse that ends a replica early. One place, so the protocols cannot drift apart.
//
// Inside an interval the engine wakes up every `wake` seconds of wall time (its predicate is
// read every few thousand events and never changes the trajectory): a stop is honoured, a
// due checkpoint written and progress reported there, wherever the run is.
// wake = min(0.5, output.checkpoint_seconds, max(0.05, output.progress_seconds)).
#pragma once
#include <chrono>
#include <functional>
#include <string>

#include "core/errors.hpp"
#include "engine/engine.hpp"
#include "run/checkpoint.hpp"
#include "run/replica.hpp"
#include "run/replica_state.hpp"

namespace grangas {

class ReplicaSession {
 public:
  // `save` fills the protocol's part of `st` from the engine before every checkpoint;
  // `by_id`: the checkpoint also holds the particles by id (run/checkpoint.hpp). `resumed`:
  // st came from a checkpoint; until the engine's watchdog has judged a window of it
  // (Engine::progress_looks), checkpoints replace checkpoint.bin and keep .prev, so a damaged
  // state that runs in place for longer than output.checkpoint_seconds before the watchdog
  // stops it never pushes the good previous checkpoint out (run_with_fallback needs it).
  ReplicaSession(const ReplicaJob& job, ReplicaState& st, bool newest_ok, bool resumed,
                 std::function<void(const Engine&)> save, bool by_id);
  ReplicaSession(const ReplicaSession&) = delete;
  ReplicaSession& operator=(const ReplicaSession&) = delete;

  // The engine's interrupt predicate: a stop, or a wake-up due.
  const Engine::Interrupt& interrupt() const { return interrupt_; }
  // Writes a checkpoint of this moment (time, counters, wall seconds, the protocol's part).
  void checkpoint(const Engine& eng);
  // At a boundary: checkpoint when due or when asked to stop; true = stop here.
  bool boundary(const Engine& eng);
  // After an interrupted advance: boundary(), then progress; true = stop here.
  bool woken(const Engine& eng, double fraction, const std::string& status);
  // Fraction of the replica done (never decreasing) and a short status, to the job's callback.
  void progress(double fraction, const std::string& status);
  // A collapse the guard could not stop: the replica ends here, its failure recorded with
  // the collapse exit code and logged.
  void collapse(const CollapseError& err);

 private:
  using Clock = std::chrono::steady_clock;
  const ReplicaJob& job_;
  ReplicaState& st_;
  CheckpointWriter writer_;
  std::function<void(const Engine&)> save_;
  bool by_id_;
  bool resumed_;
  Clock::time_point wall0_, last_checkpoint_, last_wake_;
  double wall_before_, wake_, fraction_ = 0;
  Engine::Interrupt interrupt_;
};

}  // namespace grangas
