// run/replica_session.cpp — checkpoints, wake-ups, stops, progress and collapse of one replica
// (see replica_session.hpp).
#include "run/replica_session.hpp"

#include <algorithm>

#include "core/exit_codes.hpp"
#include "core/wall_clock.hpp"
#include "run/stop.hpp"

namespace grangas {

ReplicaSession::ReplicaSession(const ReplicaJob& job, ReplicaState& st, bool newest_ok,
                               bool resumed, std::function<void(const Engine&)> save, bool by_id)
    : job_(job),
      st_(st),
      writer_(job.dir, newest_ok),
      save_(std::move(save)),
      by_id_(by_id),
      resumed_(resumed),
      wall0_(Clock::now()),
      last_checkpoint_(wall0_),
      last_wake_(wall0_),
      wall_before_(st.wall_seconds),
      wake_(std::min({0.5, job.config.output.checkpoint_seconds,
                      std::max(0.05, job.config.output.progress_seconds)})) {
  interrupt_ = [this] { return stop_signal() != 0 || seconds_since(last_wake_) >= wake_; };
}

void ReplicaSession::checkpoint(const Engine& eng) {
  st_.time = eng.time();
  st_.stats = eng.stats();
  if (save_) save_(eng);
  st_.wall_seconds = wall_before_ + seconds_since(wall0_);
  // The engine state (and the particles by id) go straight from the engine into the file:
  // no copy of them (~300 bytes per particle at N = 477,500) is ever held.
  writer_.write(st_, &eng, by_id_, !resumed_ || eng.progress_looks() > 0);
  ++st_.sequence;
  last_checkpoint_ = Clock::now();
}

bool ReplicaSession::boundary(const Engine& eng) {
  const bool stop = stop_signal() != 0;
  if (stop || seconds_since(last_checkpoint_) >= job_.config.output.checkpoint_seconds)
    checkpoint(eng);
  return stop;
}

bool ReplicaSession::woken(const Engine& eng, double fraction, const std::string& status) {
  last_wake_ = Clock::now();
  if (boundary(eng)) return true;
  progress(fraction, status);
  return false;
}

void ReplicaSession::progress(double fraction, const std::string& status) {
  fraction_ = std::max(fraction_, std::clamp(fraction, 0.0, 1.0));
  if (job_.progress) job_.progress(fraction_, status);
}

void ReplicaSession::collapse(const CollapseError& err) {
  st_.failure = err.what();
  st_.exit_code = kExitCollapse;
  st_.phase = ReplicaPhase::Done;
  job_.log(std::string("error: ") + st_.failure);
}

}  // namespace grangas
