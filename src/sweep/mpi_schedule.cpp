// sweep/mpi_schedule.cpp — rank 0's queue and dispatcher, the workers' loop (see
// mpi_schedule.hpp). Messages are small JSON texts: workers send {"type": "ready"} or a unit's
// result on tag 1; rank 0 answers on tag 2 with {"run": i, "replica": k} or {"stop": true}.
#include "sweep/mpi_schedule.hpp"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <deque>
#include <future>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/exit_codes.hpp"
#include "run/checkpoint.hpp"
#include "run/protocol.hpp"
#include "run/replica.hpp"
#include "run/run.hpp"
#include "run/stop.hpp"

namespace grangas {

namespace {

constexpr int kTagReport = 1, kTagAssign = 2;

struct Unit {
  size_t run = 0;
  uint32_t replica = 0;
  double cost = 0;
};

struct UnitResult {
  std::string status = "done";  // done | interrupted | failed
  int exit_code = 0;
  std::string error;
};

UnitResult run_unit(const ScheduledRun& r, uint32_t k) {
  UnitResult out;
  try {
    const ReplicaState s = run_replica_in(r.config, r.dir, k, true);
    if (s.phase != ReplicaPhase::Done) {
      out.status = "interrupted";
      out.exit_code = interrupted_exit_code(stop_signal());
    }
  } catch (const std::exception& e) {
    out = {"failed", exit_code_of(e), e.what()};
  }
  return out;
}

bool replica_done(const ScheduledRun& r, uint32_t k) {
  try {
    const auto c = load_checkpoint(replica_dir(r.dir, k, uint32_t(r.config.run.replicas)));
    return c && c->state.phase == ReplicaPhase::Done;
  } catch (const std::exception&) {
    return false;  // the unit itself will report the damage
  }
}

class Master {
 public:
  Master(MpiTransport& t, const std::vector<ScheduledRun>& runs,
         const std::function<void(size_t, const PointOutcome&)>& on_finished)
      : t_(t),
        runs_(runs),
        on_finished_(on_finished),
        remaining_(runs.size(), 0),
        failed_(runs.size(), false) {}

  void run() {
    for (size_t i = 0; i < runs_.size(); ++i) {
      if (runs_[i].done) continue;
      const Config& c = runs_[i].config;
      const auto r = uint32_t(c.run.replicas);
      for (uint32_t k = 0; k < r; ++k) {
        if (replica_done(runs_[i], k)) continue;
        queue_.push_back({i, k, protocol_driver(c).cost(c, k)});
        ++remaining_[i];
      }
      if (remaining_[i] == 0) finish(i);
    }
    std::stable_sort(queue_.begin(), queue_.end(),
                     [](const Unit& a, const Unit& b) { return a.cost > b.cost; });
    int active = t_.size() - 1;
    std::future<UnitResult> local;
    Unit local_unit;
    for (;;) {
      bool busy = false;
      const bool stopping = stop_signal() != 0;
      if (!local.valid() && !queue_.empty() && !stopping) {
        local_unit = queue_.front();
        queue_.pop_front();
        local = std::async(std::launch::async, run_unit, std::cref(runs_[local_unit.run]),
                           local_unit.replica);
        busy = true;
      }
      if (local.valid() && local.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
        handle(local_unit, local.get());
        busy = true;
      }
      if (auto m = t_.poll()) {
        busy = true;
        const nlohmann::json j = nlohmann::json::parse(m->bytes);
        if (j.value("type", "") == "result")
          handle({j["run"].get<size_t>(), j["replica"].get<uint32_t>(), 0},
                 {j["status"].get<std::string>(), j["exit_code"].get<int>(),
                  j["error"].get<std::string>()});
        if (!queue_.empty() && stop_signal() == 0) {
          const Unit u = queue_.front();
          queue_.pop_front();
          t_.send(m->source, kTagAssign,
                  nlohmann::json{{"run", u.run}, {"replica", u.replica}}.dump());
        } else {
          t_.send(m->source, kTagAssign, nlohmann::json{{"stop", true}}.dump());
          --active;
        }
      }
      if (active == 0 && !local.valid() && (queue_.empty() || stop_signal() != 0)) break;
      if (!busy) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }

 private:
  void handle(const Unit& u, const UnitResult& r) {
    if (r.status == "interrupted") {
      const int sig = signal_of_exit_code(r.exit_code);
      request_stop(sig != 0 ? sig : SIGTERM);
      return;
    }
    if (failed_[u.run]) return;
    if (r.status == "failed") {
      failed_[u.run] = true;
      std::erase_if(queue_, [&](const Unit& q) { return q.run == u.run; });
      on_finished_(u.run, record_failure(runs_[u.run].dir, r.exit_code, r.error));
      return;
    }
    if (--remaining_[u.run] == 0) finish(u.run);
  }

  void finish(size_t i) {
    try {
      const PoolOutcome po = finish_run(runs_[i].config, runs_[i].dir, true);
      on_finished_(i, outcome_of_summary(po.summary, po.exit_code));
    } catch (const std::exception& e) {
      on_finished_(i, record_failure(runs_[i].dir, exit_code_of(e), e.what()));
    }
  }

  MpiTransport& t_;
  const std::vector<ScheduledRun>& runs_;
  const std::function<void(size_t, const PointOutcome&)>& on_finished_;
  std::deque<Unit> queue_;
  std::vector<uint32_t> remaining_;
  std::vector<bool> failed_;
};

void worker(MpiTransport& t, const std::vector<ScheduledRun>& runs) {
  t.send(0, kTagReport, nlohmann::json{{"type", "ready"}}.dump());
  for (;;) {
    const nlohmann::json j = nlohmann::json::parse(t.wait().bytes);
    if (j.value("stop", false)) return;
    const size_t i = j["run"].get<size_t>();
    const uint32_t k = j["replica"].get<uint32_t>();
    const UnitResult r =
        i < runs.size() ? run_unit(runs[i], k) : UnitResult{"failed", 1, "unit out of range"};
    t.send(0, kTagReport,
           nlohmann::json{{"type", "result"},
                          {"run", i},
                          {"replica", k},
                          {"status", r.status},
                          {"exit_code", r.exit_code},
                          {"error", r.error}}
               .dump());
  }
}

}  // namespace

int schedule_runs(MpiTransport& t, const std::vector<ScheduledRun>& runs,
                  const std::function<void(size_t, const PointOutcome&)>& on_finished) {
  if (t.rank() == 0) {
    Master m(t, runs, on_finished);
    m.run();
  } else {
    worker(t, runs);
  }
  return stop_signal();
}

}  // namespace grangas
