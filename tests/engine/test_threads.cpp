// The engine's batch work on threads and its pair kernels: any thread count and any kernel
// give the same trajectory bit for bit (collision log, state, counters), and a run resumed
// on another thread count continues it exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "engine/engine.hpp"
#include "engine/initial_state.hpp"

namespace grangas {
namespace {

struct Result {
  std::vector<CollisionRecord> log;
  Snapshot snap;
  EngineStats stats;
  std::string state;  // save_state() inside a later call
};

using Simd = EngineParams::Simd;

// Heated: kicks every `interval`; skin 0 = cells and crossings always (no near-pair lists).
struct Heating {
  double interval = 0.02, skin = 0.0;
};

EngineParams params(uint32_t n, double e, bool heated, unsigned threads, Simd simd = Simd::Auto,
                    Heating h = {}) {
  EngineParams p;
  p.box_length = std::cbrt(n * M_PI / 6 / 0.214);
  p.restitution = e;
  p.guard_speed = 1e-8;
  p.collapse_window = 1e-9;
  p.reorder_every = 3;  // the spatial reorder runs between rebuilds too
  p.reorder_interval = heated ? 0.0 : 0.3;
  if (heated) p.forcing = WhiteNoiseParams{1.0, h.interval, n, 7};
  p.list_skin = h.skin;
  p.threads = threads;
  p.simd = simd;
  return p;
}

Result run(uint32_t n, double e, bool heated, unsigned threads, Simd simd = Simd::Auto,
           Heating h = {}) {
  const EngineParams p = params(n, e, heated, threads, simd, h);
  Engine eng(p, lattice_positions(n, p.box_length), maxwellian_velocities(n, 1.0, 3));
  EXPECT_EQ(eng.threads(), threads);
  Result r;
  eng.set_collision_log(&r.log);
  for (int k = 1; k <= 3; ++k) eng.advance_to(0.4 * k);
  r.snap = eng.snapshot();
  r.stats = eng.stats();
  // And, heated, a state inside a call: right after a kick (the predicate is asked after
  // every kick), so on lists with the lists just made.
  if (heated) {
    EXPECT_FALSE(eng.advance_to(5.0, [n = 0]() mutable { return ++n == 2; }));
    r.state = eng.save_state();
  }
  return r;
}

void expect_same(const Result& a, const Result& b) {
  ASSERT_EQ(a.log.size(), b.log.size());
  for (size_t k = 0; k < a.log.size(); ++k) {
    ASSERT_EQ(a.log[k].time, b.log[k].time) << "collision " << k;
    ASSERT_EQ(a.log[k].id_a, b.log[k].id_a) << "collision " << k;
    ASSERT_EQ(a.log[k].id_b, b.log[k].id_b) << "collision " << k;
  }
  ASSERT_EQ(a.snap.id, b.snap.id);
  EXPECT_EQ(0, std::memcmp(a.snap.pos.data(), b.snap.pos.data(), a.snap.pos.size() * sizeof(Vec3)));
  EXPECT_EQ(0, std::memcmp(a.snap.vel.data(), b.snap.vel.data(), a.snap.vel.size() * sizeof(Vec3)));
  EXPECT_EQ(a.stats.cell_crossings, b.stats.cell_crossings);
  EXPECT_EQ(a.stats.stale_events, b.stats.stale_events);
  EXPECT_EQ(a.stats.ke_integral, b.stats.ke_integral);
  EXPECT_EQ(a.stats.virial, b.stats.virial);
  EXPECT_EQ(a.stats.injected_energy, b.stats.injected_energy);
  EXPECT_EQ(a.stats.dissipated_energy, b.stats.dissipated_energy);
  EXPECT_TRUE(a.state == b.state) << "the states inside a call differ";
}

// 3000 spheres: 17 cells a side, so 2 and 3 threads split the layers into real chunks.
TEST(EngineThreads, HeatedSameTrajectoryForAnyThreadCount) {
  const Result one = run(3000, 0.5, true, 1);
  ASSERT_GT(one.stats.rebuilds, 50u) << "the batch path must be exercised";
  ASSERT_GT(one.log.size(), 3000u);
  expect_same(one, run(3000, 0.5, true, 2));
  expect_same(one, run(3000, 0.5, true, 3));
  // The pair kernels of the batch: vector (AVX2 here if the CPU has it), SSE2, scalar.
  expect_same(one, run(3000, 0.5, true, 2, Simd::Scalar));
  expect_same(one, run(3000, 0.5, true, 1, Simd::Baseline));
}

// The same on near-pair lists (kicks every 0.004, the default skin): the lists are made by
// the batch's threads and kernels, so their order must not depend on either.
TEST(EngineThreads, HeatedOnNearListsSameTrajectoryForAnyThreadCount) {
  const Heating h{.interval = 0.004, .skin = EngineParams{}.list_skin};
  const Result one = run(3000, 0.5, true, 1, Simd::Auto, h);
  ASSERT_EQ(one.stats.cell_crossings, 0u) << "every interval must run on the lists";
  ASSERT_GT(one.log.size(), 3000u);
  expect_same(one, run(3000, 0.5, true, 2, Simd::Auto, h));
  expect_same(one, run(3000, 0.5, true, 3, Simd::Auto, h));
  expect_same(one, run(3000, 0.5, true, 2, Simd::Scalar, h));
  expect_same(one, run(3000, 0.5, true, 1, Simd::Baseline, h));
}

TEST(EngineThreads, ElasticSameTrajectoryForAnyThreadCount) {
  const Result one = run(3000, 1.0, false, 1);
  ASSERT_GT(one.log.size(), 3000u);
  expect_same(one, run(3000, 1.0, false, 2));
}

// Checkpoint on 2 threads, resume on 1 (and the other way): the same numbers as the
// uninterrupted run.
TEST(EngineThreads, ResumeOnAnotherThreadCount) {
  for (const auto& [before, after] : {std::pair{2u, 1u}, std::pair{1u, 2u}}) {
    const uint32_t n = 3000;
    const EngineParams p = params(n, 0.5, true, before);
    Engine a(p, lattice_positions(n, p.box_length), maxwellian_velocities(n, 1.0, 3));
    a.advance_to(0.5);
    const Snapshot s = a.snapshot();
    const EngineStats stats = a.stats();
    const uint64_t step = a.kick_step();
    a.advance_to(1.0);
    std::vector<Vec3> pos(n), vel(n);
    for (uint32_t k = 0; k < n; ++k) pos[s.id[k]] = s.pos[k], vel[s.id[k]] = s.vel[k];
    Engine b(params(n, 0.5, true, after), pos, vel, s.time, step);
    b.restore_stats(stats);
    b.advance_to(1.0);
    expect_same({{}, a.snapshot(), a.stats()}, {{}, b.snapshot(), b.stats()});
    EXPECT_GT(a.stats().collisions, stats.collisions + 1000);
  }
}

// The vector kernels read four candidates at a time past the end of a range (masked): small
// boxes (3 and 4 cells a side, where every row wraps) and every N mod 4 give the scalar
// kernel's trajectory. (The wrap itself, shared by all kernels, is checked against the
// reference engine: ReferenceEngine.GlobalKicksSmallBoxesSameEvents.)
TEST(EngineThreads, KernelsAgreeInSmallBoxesAndAnyRemainder) {
  // 20 to 35 spheres: 3 cells a side; 64: 4; 101: 5.
  for (uint32_t n : {20u, 21u, 23u, 30u, 31u, 33u, 35u, 64u, 101u}) {
    auto go = [&](unsigned threads, Simd simd) {
      EngineParams p = params(n, 0.5, true, threads, simd);
      p.forcing->kicked = n & ~1u;  // N_k even
      Engine eng(p, lattice_positions(n, p.box_length), maxwellian_velocities(n, 1.0, 5));
      Result r;
      eng.set_collision_log(&r.log);
      eng.advance_to(8.0);
      r.snap = eng.snapshot();
      r.stats = eng.stats();
      return r;
    };
    const Result scalar = go(1, Simd::Scalar);
    ASSERT_GT(scalar.log.size(), 15u * n) << "N = " << n;
    ASSERT_GT(scalar.stats.rebuilds, 50u);
    SCOPED_TRACE("N = " + std::to_string(n));
    expect_same(scalar, go(1, Simd::Auto));
    expect_same(scalar, go(2, Simd::Baseline));
  }
}

// With more than one thread the next kick's draws are made ahead, during the event loop,
// with the strength of that moment. A strength changed between calls (as the run's
// equilibration does) and scratch released between calls must still give the in-place
// draws: the same trajectory as on one thread, and one that differs from the unchanged run.
TEST(EngineThreads, KicksDrawnAheadFollowAStrengthChange) {
  const uint32_t n = 3000;
  auto changed = [&](unsigned threads, bool change = true) {
    const EngineParams p = params(n, 0.5, true, threads);
    Engine eng(p, lattice_positions(n, p.box_length), maxwellian_velocities(n, 1.0, 3));
    Result r;
    eng.set_collision_log(&r.log);
    eng.advance_to(0.3);
    if (change) eng.set_noise_strength(2.5);
    eng.advance_to(0.6);
    eng.release_scratch();
    if (change) eng.set_noise_strength(0.5);
    eng.advance_to(0.9);
    r.snap = eng.snapshot();
    r.stats = eng.stats();
    return r;
  };
  const Result one = changed(1);
  expect_same(one, changed(2));
  expect_same(one, changed(3));
  const Result plain = changed(2, false);  // strength 1 throughout
  expect_same(changed(1, false), plain);
  EXPECT_GT(one.stats.injected_energy, 1.2 * plain.stats.injected_energy);
}

}  // namespace
}  // namespace grangas
