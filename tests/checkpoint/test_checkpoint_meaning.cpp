// Checkpoints checked for meaning after the checksum: a checkpoint with a
// valid checksum but a data-set count of 100,000 (config: 2), a NaN position, a position
// outside the box, two overlapping spheres, a particle too many, an infinite velocity, a time
// before the start, or an engine state that is not that of its particles, is refused, and the
// previous checkpoint is used; so is one whose counters, energies or records contradict each
// other (a collision or approach-speed counter of 2^62, a data-set T of 1e300, a NaN
// equilibration T, an energy that the injected and dissipated sums do not balance); with no
// sensible checkpoint left the resume is refused (exit 2).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "checkpoint/process_util.hpp"
#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "run/checkpoint.hpp"
#include "run/checkpoint_checks.hpp"
#include "run/plan.hpp"
#include "run/protocol.hpp"
#include "run/replica_session.hpp"
#include "run/run.hpp"

namespace grangas {
namespace {

using namespace testing_util;

const char* kConfig = R"(
[system]
n_particles = 64
restitution = 0.8
[run]
equilibration = 2
data_sets = 2
data_set_interval = 5
seed = 8
)";

class Meaning : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("grangas_meaning_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    config_ = parse_config(kConfig);
    plan_ = make_plan(config_);
    run_replica_in(config_, dir_, 0, true);  // a finished replica: its final checkpoint
    good_ = decode_checkpoint(slurp(dir_ / kCheckpointFile), "good");
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  std::function<void(const ReplicaState&)> checker() const {
    return [this](const ReplicaState& s) { check_checkpoint_meaning(s, config_, plan_, 0); };
  }
  // Writes `bad` as the newest checkpoint over the good one as the previous.
  void install(const ReplicaState& bad) {
    write_file_atomic(dir_ / kCheckpointPrevFile, encode_checkpoint(good_));
    write_file_atomic(dir_ / kCheckpointFile, encode_checkpoint(bad));
  }
  fs::path dir_;
  Config config_;
  RunPlan plan_;
  ReplicaState good_;
};

TEST_F(Meaning, TheRunsOwnCheckpointPasses) {
  EXPECT_NO_THROW(check_checkpoint_meaning(good_, config_, plan_, 0));
  EXPECT_FALSE(good_.engine_state.empty());
}

TEST_F(Meaning, EachNonsenseIsRefusedAndThePreviousCheckpointUsed) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<std::pair<std::string, std::function<void(ReplicaState&)>>> cases = {
      {"data sets", [](ReplicaState& s) { s.data_sets = 100000; }},
      {"position", [&](ReplicaState& s) { s.pos[5].y = nan; }},  // not finite
      {"velocity", [&](ReplicaState& s) { s.vel[7].x = inf; }},  // not finite
      {"outside the box", [&](ReplicaState& s) { s.pos[3].z = plan_.box_length + 0.25; }},
      {"outside the box", [&](ReplicaState& s) { s.pos[3].x = -1e-3; }},
      {"overlap",
       [](ReplicaState& s) {
         s.pos[10] = s.pos[11] + Vec3{0.5, 0, 0};
       }},
      {"particles",
       [](ReplicaState& s) {
         s.pos.push_back(s.pos[0]);
         s.vel.push_back(s.vel[0]);
       }},
      {"times", [](ReplicaState& s) { s.time = -1; }},
      // The high byte of particle 3's x in the engine state (a 200-byte header, then 104 bytes
      // per particle, position first): the state no longer matches the stored particles.
      {"engine state", [](ReplicaState& s) { s.engine_state[200 + 104 * 3 + 7] ^= 0x10; }},
      {"seed", [](ReplicaState& s) { s.seed += 1; }},
      // Counters, energies and records against what their neighbours imply. The engine state
      // is dropped (as in a version-1 file, which has none), so that these bounds alone must
      // refuse them: with it, its own counters would differ from the recorded ones.
      {"collisions", [](ReplicaState& s) { s.stats.collisions = uint64_t(1) << 62; }},
      {"approach", [](ReplicaState& s) { s.stats.approach_speed[12] = uint64_t(1) << 62; }},
      {"temperature", [](ReplicaState& s) { s.sets[1].temperature = 1e300; }},
      {"equilibration T", [nan](ReplicaState& s) { s.eq.result.temperature = nan; }},
      {"collision frequency", [](ReplicaState& s) { s.sets[0].collision_frequency *= 3; }},
      {"kinetic energy", [](ReplicaState& s) { s.stats.dissipated_energy *= 1.001; }},
      {"kinetic energy", [](ReplicaState& s) { s.vel[4] *= 1.1; }},
      {"kicks", [](ReplicaState& s) { s.stats.kicks += 1; }},
      {"F", [](ReplicaState& s) { s.eq.result.strength *= 1.5; }},
      {"sampler", [](ReplicaState& s) { s.sampler.curves[1][0][0] *= 1.001; }},
      {"pooled", [](ReplicaState& s) { s.sampler.pooled_counts[3] += 1; }},
      {"mean temperature", [](ReplicaState& s) { s.sets[0].mean_temperature = 1e300; }},
      // The recorded counters must be the engine state's own (stale events: bounded by no
      // other check, so only this one can refuse it).
      {"engine state", [](ReplicaState& s) { s.stats.stale_events += 1; }},
  };
  for (const auto& [what, mutate] : cases) {
    ReplicaState bad = good_;
    mutate(bad);
    if (what != "engine state" && what != "seed" && what != "particles" && what != "data sets" &&
        what != "times" && what != "overlap" && what != "position" && what != "velocity" &&
        what != "outside the box")
      bad.engine_state.clear();
    // The overlap case must stay inside the box to test the overlap check alone.
    for (Vec3& p : bad.pos)
      for (int d = 0; d < 3; ++d)
        if (what == "overlap" && p[d] >= plan_.box_length) p[d] -= plan_.box_length;
    install(bad);
    const auto loaded = load_checkpoint(dir_, checker());
    ASSERT_TRUE(loaded) << what;
    EXPECT_EQ(loaded->file.filename(), kCheckpointPrevFile) << what;
    EXPECT_FALSE(loaded->newest_ok) << what;
    ASSERT_EQ(loaded->warnings.size(), 1u) << what;
    EXPECT_NE(loaded->warnings[0].find("fails the meaning checks"), std::string::npos)
        << loaded->warnings[0];
    // Refused by the check the case is named for, not by another one.
    EXPECT_NE(loaded->warnings[0].find(what), std::string::npos)
        << what << ": " << loaded->warnings[0];
    EXPECT_LT(loaded->warnings[0].size(), 400u) << loaded->warnings[0];
  }
}

// Without its engine state the run's own checkpoint still passes the counter bounds (they
// hold for any run, not only for one that kept its engine state).
TEST_F(Meaning, TheRunsOwnCountersPassWithoutTheEngineState) {
  ReplicaState s = good_;
  s.engine_state.clear();
  EXPECT_NO_THROW(check_checkpoint_meaning(s, config_, plan_, 0));
}

TEST_F(Meaning, NoSensibleCheckpointLeftIsBadInput) {
  ReplicaState bad = good_;
  bad.data_sets = 100000;
  write_file_atomic(dir_ / kCheckpointFile, encode_checkpoint(bad));
  write_file_atomic(dir_ / kCheckpointPrevFile, encode_checkpoint(bad));
  EXPECT_THROW(load_checkpoint(dir_, checker()), InputError);
  // The binary: one line, exit 2.
  EXPECT_EQ(run({GRANGAS_EXE, "run", "--resume", dir_.string(), "--quiet"}, dir_ / "r.log"), 2);
  const std::string err = slurp(dir_ / "r.log");
  EXPECT_NE(err.find("fails the meaning checks"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

// A state that the engine's watchdog finds stuck (StuckError) came from a damaged checkpoint
// that passed every check: the replica runs again from the previous checkpoint, with one
// warning line, and the damaged newest file is never rotated into .prev; stuck again, or with
// no previous file, it is bad input naming the file; stuck on a fresh start is rethrown.
TEST_F(Meaning, AStuckStateFallsBackToThePreviousCheckpoint) {
  install(good_);
  std::vector<std::string> log;
  std::vector<std::pair<std::string, bool>> runs;  // file and newest_ok of each attempt
  auto runner = [&](bool stuck_on_prev) {
    return [&, stuck_on_prev](std::optional<LoadedCheckpoint> c) {
      runs.emplace_back(c ? c->file.filename().string() : "", c ? c->newest_ok : true);
      if (c && (c->file.filename() == kCheckpointFile || stuck_on_prev))
        throw StuckError("the event loop made no progress: test");
      return c ? c->state : ReplicaState{};
    };
  };
  auto previous = [&] { return load_checkpoint(dir_, checker(), true); };
  auto logger = [&](const std::string& s) { log.push_back(s); };
  const ReplicaState s =
      run_with_fallback(load_checkpoint(dir_, checker()), previous, runner(false), logger);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].first, kCheckpointFile);
  EXPECT_EQ(runs[1].first, kCheckpointPrevFile);
  EXPECT_FALSE(runs[1].second);  // the writer must not rotate the damaged newest file
  EXPECT_EQ(s.sets.size(), good_.sets.size());
  ASSERT_EQ(log.size(), 1u);
  EXPECT_NE(log[0].find("makes no progress"), std::string::npos) << log[0];
  EXPECT_NE(log[0].find("using the previous checkpoint"), std::string::npos) << log[0];

  runs.clear();
  try {
    run_with_fallback(load_checkpoint(dir_, checker()), previous, runner(true), logger);
    ADD_FAILURE() << "a state stuck twice was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(kCheckpointPrevFile), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
  EXPECT_EQ(runs.size(), 2u);
  fs::remove(dir_ / kCheckpointPrevFile);
  EXPECT_THROW(run_with_fallback(load_checkpoint(dir_, checker()), previous, runner(false), logger),
               InputError);
  auto always = [](std::optional<LoadedCheckpoint>) -> ReplicaState {
    throw StuckError("the event loop made no progress: test");
  };
  EXPECT_THROW(run_with_fallback(std::nullopt, previous, always, logger), StuckError);
}

}  // namespace
}  // namespace grangas

namespace grangas {
namespace {

// An extended run (`--resume DIR --set run.data_sets=M`) checks its checkpoints as strictly
// as the run that wrote them: against their own configuration, not skipped because the data
// sets asked for differ (the engine threads may differ as well).
TEST_F(Meaning, AnExtendedRunChecksItsCheckpointsToo) {
  Config extended = config_;
  extended.run.data_sets = 4;
  extended.engine.threads = 2;
  const ProtocolDriver& proto = protocol_driver(extended);
  const RunPlan plan = make_plan(extended);
  EXPECT_NO_THROW(proto.check_meaning(good_, extended, plan, 0));
  ReplicaState bad = good_;
  bad.sets[1].temperature = 1e300;
  bad.engine_state.clear();
  EXPECT_THROW(proto.check_meaning(bad, extended, plan, 0), InputError);
}

// A resumed state may be one that runs in place until the watchdog stops it: until the engine
// has judged a window of it (progress_looks() > 0), the session's checkpoints replace
// checkpoint.bin and keep checkpoint.prev.bin, the file the fallback needs; once judged,
// they rotate as always. (Before, a damaged checkpoint.bin was rotated over the good .prev by
// the first checkpoint written, so the fallback ran the damaged state again.)
TEST_F(Meaning, AResumedStateKeepsThePreviousCheckpointUntilTheWatchdogHasJudgedIt) {
  install(good_);
  write_file_atomic(dir_ / kCheckpointFile, "the newest, maybe damaged");
  const std::string prev = slurp(dir_ / kCheckpointPrevFile);
  EngineParams ep = engine_params(plan_, config_);
  ep.interrupt_every = 256;  // the watchdog looks on the interrupt's branch
  ep.watch_events = 256;
  Engine eng(ep, good_.engine_state);
  ReplicaState st = good_;
  const ReplicaJob job{config_, plan_, 0, dir_, [](const std::string&) {}, {}};
  ReplicaSession session(job, st, true, true, nullptr, true);
  ASSERT_EQ(eng.progress_looks(), 0u);
  session.checkpoint(eng);
  EXPECT_EQ(slurp(dir_ / kCheckpointPrevFile), prev);
  const std::string first = slurp(dir_ / kCheckpointFile);
  EXPECT_NE(first, "the newest, maybe damaged");
  // 64 particles: events until the watchdog has judged a window (a few of 256 each).
  for (int i = 0; i < 1000 && eng.progress_looks() == 0; ++i)
    eng.advance_to(eng.time() + plan_.collision_time);
  ASSERT_GT(eng.progress_looks(), 0u);
  session.checkpoint(eng);
  EXPECT_EQ(slurp(dir_ / kCheckpointPrevFile), first);
  // A fresh replica's session rotates from its first checkpoint.
  ReplicaSession fresh(job, st, true, false, nullptr, true);
  const std::string newest = slurp(dir_ / kCheckpointFile);
  Engine unjudged(ep, good_.engine_state);
  fresh.checkpoint(unjudged);
  EXPECT_EQ(slurp(dir_ / kCheckpointPrevFile), newest);
}

}  // namespace
}  // namespace grangas
