// The engine's unsynchronised state: advance_to() interrupted at event counts drawn from a
// fixed seed, the state saved and an engine rebuilt from the bytes, gives the collision log,
// final state and counters of the uninterrupted run bit for bit (global kicks, few kicks, no
// forcing with periodic re-sorting); damaged state bytes are refused, never crash; kick
// events do not count towards the collapse detector; freeing the scratch changes nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "core/errors.hpp"
#include "engine/engine.hpp"
#include "engine/initial_state.hpp"

namespace grangas {
namespace {

struct StateCase {
  uint32_t n = 300, kicked = 300;
  bool forced = true;
  double reorder_interval = 0;
  uint64_t reorder_collisions = 0;
  double e = 0.6;
  double interval = 0.02;  // between kicks when all are kicked
  double headroom = 1.1;   // EngineParams::list_headroom
  bool listed = false;     // every interval must run on near-pair lists (no crossings)
  bool relists = false;    // some lists must be re-made mid-interval
};

EngineParams params(const StateCase& c) {
  EngineParams p;
  p.box_length = std::cbrt(c.n * M_PI / 6 / 0.2);
  p.restitution = c.e;
  p.guard_speed = 1e-8;
  p.collapse_window = 1e-12;
  p.reorder_interval = c.reorder_interval;
  p.reorder_collisions = c.reorder_collisions;
  p.interrupt_every = 32;
  if (c.forced) p.forcing = WhiteNoiseParams{0.3, c.interval * c.kicked / c.n, c.kicked, 5};
  p.list_headroom = c.headroom;
  return p;
}

bool same_stats(const EngineStats& a, const EngineStats& b) {
  return a.collisions == b.collisions && a.guarded_collisions == b.guarded_collisions &&
         a.cell_crossings == b.cell_crossings && a.stale_events == b.stale_events &&
         a.kicks == b.kicks && a.kick_events == b.kick_events && a.rebuilds == b.rebuilds &&
         a.injected_energy == b.injected_energy && a.dissipated_energy == b.dissipated_energy &&
         a.virial == b.virial && a.ke_integral == b.ke_integral;
}

void check_interrupted_equals_uninterrupted(const StateCase& c) {
  const EngineParams p = params(c);
  const auto pos = lattice_positions(c.n, p.box_length);
  const auto vel = maxwellian_velocities(c.n, 1.0, 3);
  const std::vector<double> targets = {0.5, 1.0, 1.7, 3.0, 5.0, 8.0};

  std::vector<CollisionRecord> log_a;
  Engine a(p, pos, vel);
  a.set_collision_log(&log_a);
  for (double t : targets) EXPECT_TRUE(a.advance_to(t));

  std::vector<CollisionRecord> log_b;
  Engine b(p, pos, vel);
  b.set_collision_log(&log_b);
  std::mt19937_64 rng(77);
  int interruptions = 0;
  // Interrupt at about one check in 12, i.e. at event counts a few hundred apart.
  auto interrupt = [&] { return rng() % 12 == 0; };
  for (double t : targets) {
    while (!b.advance_to(t, interrupt)) {
      ++interruptions;
      const double before = b.time();
      const std::string state = b.save_state();
      b = Engine(p, state);  // a fresh engine from the bytes alone
      b.set_collision_log(&log_b);
      ASSERT_EQ(b.time(), before);
      ASSERT_EQ(b.save_state(), state);  // the round trip loses nothing
    }
  }
  EXPECT_GE(interruptions, 10);
  ASSERT_EQ(log_a.size(), log_b.size());
  EXPECT_GT(log_a.size(), 2000u);
  for (size_t k = 0; k < log_a.size(); ++k) {
    ASSERT_EQ(log_a[k].time, log_b[k].time) << "collision " << k;
    ASSERT_EQ(log_a[k].id_a, log_b[k].id_a) << "collision " << k;
    ASSERT_EQ(log_a[k].id_b, log_b[k].id_b) << "collision " << k;
  }
  const Snapshot sa = a.snapshot(), sb = b.snapshot();
  ASSERT_EQ(sa.id, sb.id);
  EXPECT_EQ(0, std::memcmp(sa.pos.data(), sb.pos.data(), sa.pos.size() * sizeof(Vec3)));
  EXPECT_EQ(0, std::memcmp(sa.vel.data(), sb.vel.data(), sa.vel.size() * sizeof(Vec3)));
  EXPECT_TRUE(same_stats(a.stats(), b.stats()));
  if (c.listed) EXPECT_EQ(a.stats().cell_crossings, 0u);
  // One batch per kick and per segment; more are lists re-made mid-interval.
  if (c.relists) EXPECT_GT(a.stats().rebuilds, a.stats().kick_events + targets.size() + 3);
  EXPECT_EQ(a.kick_step(), b.kick_step());
  EXPECT_EQ(a.save_state(), b.save_state());
}

TEST(EngineState, InterruptedGlobalKicksBitForBit) {
  check_interrupted_equals_uninterrupted({});
}
// Interrupted mid-interval on near-pair lists: the lists are state (saved and checked), and
// so are positions that have drifted out of their cells. Headroom 1: lists also re-made
// mid-interval (one batch per kick and per call otherwise).
TEST(EngineState, InterruptedOnNearListsBitForBit) {
  check_interrupted_equals_uninterrupted({.interval = 0.004, .listed = true});
  check_interrupted_equals_uninterrupted({.interval = 0.004, .headroom = 1.0, .relists = true});
}
TEST(EngineState, InterruptedFewKicksBitForBit) {
  check_interrupted_equals_uninterrupted({.kicked = 10});
}
TEST(EngineState, InterruptedUnforcedWithReorderingBitForBit) {
  check_interrupted_equals_uninterrupted({.forced = false, .reorder_interval = 0.3, .e = 0.95});
}
// Segments of 250 collisions (the driver's schedule without forcing): the count within the
// segment is state, so an engine resumed mid-segment re-sorts after the same collision.
TEST(EngineState, InterruptedUnforcedWithCollisionSegmentsBitForBit) {
  check_interrupted_equals_uninterrupted({.forced = false, .reorder_collisions = 250, .e = 0.95});
}

// A fresh engine, never advanced, is a state too: its bytes restore (they had no cell lists,
// refused as "cell lists inconsistent": the cooling driver checkpoints its t = 0 sample) and
// the restored engine runs the fresh one's trajectory.
TEST(EngineState, FreshEngineStateRestoresBitForBit) {
  for (const StateCase& c :
       {StateCase{}, StateCase{.forced = false, .reorder_interval = 0.3, .e = 0.95}}) {
    const EngineParams p = params(c);
    const auto pos = lattice_positions(c.n, p.box_length);
    const auto vel = maxwellian_velocities(c.n, 1.0, 3);
    Engine a(p, pos, vel);
    const std::string state = a.save_state();
    Engine b(p, state);
    EXPECT_EQ(b.save_state(), state);
    EXPECT_TRUE(a.advance_to(2.0));
    EXPECT_TRUE(b.advance_to(2.0));
    EXPECT_GT(a.stats().collisions, 500u);
    EXPECT_TRUE(same_stats(a.stats(), b.stats()));
    EXPECT_EQ(a.save_state(), b.save_state());
  }
}

// An interrupted call must be continued with the same target.
// release_scratch() between data sets (what the run driver does before its correlation pass)
// frees only scratch: the run continues bit for bit, with global kicks and with few kicks, and
// the scratch is really freed (Engine::bytes() drops).
TEST(EngineState, ReleasedScratchChangesNothing) {
  for (const uint32_t kicked : {300u, 10u}) {
    const StateCase c{.kicked = kicked};
    EngineParams p = params(c);
    p.threads = 2;  // with global kicks, the draws made ahead are scratch too
    const auto pos = lattice_positions(c.n, p.box_length);
    const auto vel = maxwellian_velocities(c.n, 1.0, 3);
    std::vector<CollisionRecord> log_a, log_b;
    Engine a(p, pos, vel), b(p, pos, vel);
    const size_t fresh = Engine(p, pos, vel).bytes();  // no scratch made yet
    a.set_collision_log(&log_a);
    b.set_collision_log(&log_b);
    for (double t : {1.0, 2.0, 3.5, 5.0}) {
      ASSERT_TRUE(a.advance_to(t));
      ASSERT_TRUE(b.advance_to(t));
      const size_t before = b.bytes();
      b.release_scratch();
      EXPECT_EQ(b.bytes(), fresh) << "kicked " << kicked << ", t = " << t;  // all of it freed
      if (kicked == c.n) {
        EXPECT_GT(before, fresh + 60 * c.n) << "kicked " << kicked;  // it was there to free
      }
    }
    ASSERT_GT(log_a.size(), 1000u);
    ASSERT_EQ(log_a.size(), log_b.size());
    for (size_t k = 0; k < log_a.size(); ++k) {
      ASSERT_EQ(log_a[k].time, log_b[k].time) << "collision " << k;
      ASSERT_EQ(log_a[k].id_a, log_b[k].id_a) << "collision " << k;
      ASSERT_EQ(log_a[k].id_b, log_b[k].id_b) << "collision " << k;
    }
    EXPECT_TRUE(same_stats(a.stats(), b.stats()));
    EXPECT_EQ(a.save_state(), b.save_state());
  }
}

TEST(EngineState, InterruptedCallMustBeContinued) {
  const StateCase c;
  const EngineParams p = params(c);
  Engine e(p, lattice_positions(c.n, p.box_length), maxwellian_velocities(c.n, 1.0, 3));
  EXPECT_FALSE(e.advance_to(1.0, [] { return true; }));
  EXPECT_THROW(e.advance_to(2.0), std::invalid_argument);
  EXPECT_TRUE(e.advance_to(1.0));
  EXPECT_EQ(e.time(), 1.0);
}

// The checkpoint's length prefix is state_bytes(): it must be the size save_state() writes, with
// and without the TC model's memory, mid-interval and synchronised.
TEST(EngineState, StateBytesIsTheSizeWritten) {
  for (const double tc : {0.0, 0.01}) {
    const StateCase c;
    EngineParams p = params(c);
    p.tc_time = tc;
    Engine e(p, lattice_positions(c.n, p.box_length), maxwellian_velocities(c.n, 1.0, 3));
    EXPECT_EQ(e.state_bytes(), e.save_state().size());
    e.advance_to(0.5, [n = 0]() mutable { return ++n == 3; });
    EXPECT_EQ(e.state_bytes(), e.save_state().size()) << "tc_time " << tc;
    EXPECT_TRUE(e.advance_to(0.5));
    EXPECT_EQ(e.state_bytes(), e.save_state().size()) << "tc_time " << tc;
  }
}

// Damaged bytes (a byte changed at random places, truncation) are either refused with
// std::invalid_argument or decode to some engine; never a crash or an endless loop.
TEST(EngineState, DamagedStateIsRefusedNotACrash) {
  const StateCase c{.n = 60, .kicked = 10};
  const EngineParams p = params(c);
  Engine e(p, lattice_positions(c.n, p.box_length), maxwellian_velocities(c.n, 1.0, 3));
  ASSERT_FALSE(e.advance_to(0.5, [n = 0]() mutable { return ++n == 3; }));
  const std::string good = e.save_state();
  std::mt19937_64 rng(9);
  int refused = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::string bad = good;
    const size_t at = rng() % bad.size();
    bad[at] = char(bad[at] ^ (1u << (rng() % 8)));
    if (trial % 4 == 0) bad.resize(rng() % good.size());
    try {
      Engine f(p, bad);
      f.advance_to(0.5, [n = 0]() mutable { return ++n > 400; });  // the call it was in
    } catch (const std::invalid_argument&) {
      ++refused;
    } catch (const CollapseError&) {
    }
  }
  EXPECT_GT(refused, 100);  // every truncation and every broken index or link is refused
  EXPECT_THROW(Engine(p, std::string_view("short")), std::invalid_argument);
}

// A state whose bytes decode but whose numbers contradict each other is refused: a running
// kinetic energy that is not the particles' (it let a damaged speed pass the energy bound), a
// collapse window opened before its segment or after now (a false collapse), an event
// predicted into the past or beyond the horizon (time would run backwards).
TEST(EngineState, ContradictoryNumbersAreRefused) {
  const StateCase c{.n = 60, .kicked = 10};
  const EngineParams p = params(c);
  Engine e(p, lattice_positions(c.n, p.box_length), maxwellian_velocities(c.n, 1.0, 3));
  ASSERT_FALSE(e.advance_to(0.5, [n = 0]() mutable { return ++n == 3; }));
  const std::string good = e.save_state();
  ASSERT_NO_THROW(Engine(p, good));
  // u32 magic, version, N, M | f64 skin, headroom | u32 species count (0) | t, ke, next kick,
  // stop, target, segment start, collapse start, F | ... | particles (104 bytes: r, v, t, cell,
  // next, id, t_coll, ...) | cell heads (u32 each) | u64 segment collisions (no lists here).
  uint32_t m = 0;
  std::memcpy(&m, good.data() + 12, 4);
  const size_t particles = good.size() - 8 - 4 * size_t(m) * m * m - 104 * size_t(c.n);
  auto with = [&](size_t at, double x) {
    std::string b = good;
    std::memcpy(b.data() + at, &x, 8);
    return b;
  };
  auto f64 = [&](size_t at) {
    double x;
    std::memcpy(&x, good.data() + at, 8);
    return x;
  };
  const double t = e.time();
  ASSERT_EQ(f64(36), t);
  // Particle 0's own time (delayed states: its last event, never after now): the layout holds.
  ASSERT_GE(f64(particles + 48), 0.0);
  ASSERT_LE(f64(particles + 48), t);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"kinetic energy", with(44, 2 * f64(44))},
      {"collapse window", with(84, t + 0.25)},
      {"collapse window", with(84, -1.0)},
      {"event", with(particles + 68, t - 0.1)},     // particle 0's collision, in the past
      {"event", with(particles + 104 + 76, 1e10)},  // particle 1's crossing, past the stop
  };
  for (const auto& [what, bytes] : cases) {
    try {
      Engine f(p, bytes);
      ADD_FAILURE() << what << " was accepted";
    } catch (const std::invalid_argument& err) {
      EXPECT_NE(std::string(err.what()).find(what == "event" ? "out of range" : what),
                std::string::npos)
          << what << ": " << err.what();
    }
  }
}

// A version-2 state (written before the near-pair lists: no list parameters, no list flag)
// resumes on its own cells without lists, whatever the parameters say, bit for bit; and
// the version-3 state it saves again keeps those cells (it once said "cell grid of other
// parameters"). Made here from a list-free version-4 state by cutting those fields (and the
// species count) out.
TEST(EngineState, Version2StateResumesWithoutLists) {
  StateCase c{.interval = 0.004};
  EngineParams old_p = params(c);
  old_p.list_skin = 0;
  const auto pos = lattice_positions(c.n, old_p.box_length);
  const auto vel = maxwellian_velocities(c.n, 1.0, 3);
  Engine a(old_p, pos, vel);
  a.advance_to(1.0);
  Engine b(old_p, pos, vel);
  ASSERT_FALSE(b.advance_to(1.0, [n = 0]() mutable { return ++n == 40; }));
  const std::string v5 = b.save_state();
  // u32 magic, version, N, M | f64 skin, headroom | u32 K | 8 f64, 3 u64, u32 | in-segment |
  // listed ... | u64 segment collisions (v5, last)
  std::string v2 = v5.substr(0, 4) + std::string("\x02\0\0\0", 4) + v5.substr(8, 8) +
                   v5.substr(36, 96) + v5.substr(136, v5.size() - 136 - 8);
  ASSERT_EQ(v5.substr(4, 4), std::string("\x05\0\0\0", 4));
  ASSERT_EQ(v5.substr(32, 4), std::string("\0\0\0\0", 4));  // K = 0
  const EngineParams new_p = params(c);  // the default skin: cells of another width
  ASSERT_GT(new_p.list_skin, 0);
  Engine r(new_p, v2);
  EXPECT_FALSE(r.advance_to(1.0, [n = 0]() mutable { return ++n == 30; }));
  Engine r4(new_p, r.save_state());  // the version-5 state of a version-2 run
  EXPECT_TRUE(r4.advance_to(1.0));
  EXPECT_EQ(r4.save_state(), a.save_state());
  EXPECT_GT(r4.stats().cell_crossings, 0u);  // on cells, as the run that wrote it
}

// A version-4 state (before the segment's collision count) taken mid-segment resumes; its
// segment counts its collisions from the resume on, so it ends at most K collisions later,
// and the run continues on the collision schedule. Made from a version-5 state by cutting
// the count off.
TEST(EngineState, Version4StateResumesItsSegment) {
  const StateCase c{.forced = false, .reorder_collisions = 400, .e = 0.9};
  const EngineParams p = params(c);
  Engine b(p, lattice_positions(c.n, p.box_length), maxwellian_velocities(c.n, 1.0, 3));
  ASSERT_FALSE(b.advance_to(6.0, [n = 0]() mutable { return ++n == 20; }));
  const uint64_t done = b.stats().collisions, batches = b.stats().rebuilds;
  ASSERT_GT(done % 400, 0u);  // mid-segment, with collisions counted in it
  const std::string v5 = b.save_state();
  std::string v4 = v5.substr(0, v5.size() - 8);
  v4.replace(4, 4, std::string("\x04\0\0\0", 4));
  Engine r(p, v4);
  ASSERT_TRUE(r.advance_to(6.0));
  const uint64_t after = r.stats().collisions - done;
  ASSERT_GT(after, 800u);
  // The resumed segment ends 400 collisions after the resume, then one per 400 collisions.
  EXPECT_EQ(r.stats().rebuilds - batches, after / 400);
  EXPECT_EQ(r.save_state().substr(4, 4), std::string("\x05\0\0\0", 4));
}

// A version-3 state (written before species: no species count) of a monodisperse run saved
// mid-interval resumes bit for bit. Made from the version-5 state by cutting out K = 0 and
// the segment count.
TEST(EngineState, Version3StateResumes) {
  StateCase c{.interval = 0.01};
  EngineParams p = params(c);
  p.list_skin = 0;  // on cells (a listed state would also hold the lists' pad)
  const auto pos = lattice_positions(c.n, p.box_length);
  const auto vel = maxwellian_velocities(c.n, 1.0, 3);
  Engine a(p, pos, vel);
  a.advance_to(1.0);
  Engine b(p, pos, vel);
  ASSERT_FALSE(b.advance_to(1.0, [n = 0]() mutable { return ++n == 40; }));
  const std::string v5 = b.save_state();
  ASSERT_EQ(v5.substr(128, 8), std::string("\x01\0\0\0\0\0\0\0", 8)) << "listed";
  const std::string v3 = v5.substr(0, 4) + std::string("\x03\0\0\0", 4) + v5.substr(8, 24) +
                         v5.substr(36, v5.size() - 36 - 8);
  Engine r(p, v3);
  EXPECT_TRUE(r.advance_to(1.0));
  EXPECT_EQ(r.save_state(), a.save_state());
  EngineParams mixed = p;  // a state before species is monodisperse
  mixed.mixture.species = {{1, 1}, {1, 2}};
  EXPECT_THROW(Engine(mixed, v3), std::invalid_argument);
}

// The same for a state saved mid-interval on near-pair lists (after collisions: the lists
// are not empty), damaged in its last third (the lists, the cell heads and the last
// particles) or anywhere: refused or some engine that continues its call, never a crash or
// a loop that makes no progress (a damaged speed above the lists' bound is refused).
TEST(EngineState, DamagedListedStateIsRefusedNotACrash) {
  const StateCase c{.n = 60, .kicked = 60, .interval = 0.004};
  const EngineParams p = params(c);
  Engine e(p, lattice_positions(c.n, p.box_length), maxwellian_velocities(c.n, 1.0, 3));
  ASSERT_TRUE(e.advance_to(1.0));
  ASSERT_FALSE(e.advance_to(1.5, [n = 0]() mutable { return ++n == 3; }));
  ASSERT_GT(e.stats().collisions, 100u);
  const std::string good = e.save_state();
  // u32 magic, version, N, M | f64 skin, headroom | u32 K | 8 f64, 3 u64, u32 | in-segment |
  // listed
  ASSERT_EQ(good.substr(128, 8), std::string("\x01\0\0\0\x01\0\0\0", 8)) << "not listed";
  std::mt19937_64 rng(10);
  int refused = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::string bad = good;
    const size_t tail = good.size() / 3;
    const size_t at = trial % 2 ? rng() % good.size() : good.size() - 1 - rng() % tail;
    bad[at] = char(bad[at] ^ (1u << (rng() % 8)));
    if (trial % 4 == 0) bad.resize(good.size() - 1 - rng() % tail);
    try {
      Engine f(p, bad);
      f.advance_to(1.5, [n = 0]() mutable { return ++n > 400; });
    } catch (const std::invalid_argument&) {
      ++refused;
    } catch (const CollapseError&) {
    }
  }
  EXPECT_GT(refused, 150);
}

// A million kick events within the collapse window are no collapse: only
// collisions count. 2^20 kick events every 1e-6 span 1.05 time units < the window of 1.5 (the
// old detector, counting every event, threw here), while 2^20 collisions, at about
// N/2 * omega_E ~ 500 per unit time here, span ~2000 units.
TEST(EngineState, KickEventsDoNotCountAsCollapse) {
  EngineParams p;
  const uint32_t n = 200;
  p.box_length = std::cbrt(n * M_PI / 6 / 0.2);
  p.restitution = 1.0;
  p.collapse_window = 1.5;
  p.forcing = WhiteNoiseParams{1e-3, 1e-6, 2, 7};
  Engine e(p, lattice_positions(n, p.box_length), maxwellian_velocities(n, 1.0, 2));
  EXPECT_NO_THROW(e.advance_to(1.2));
  EXPECT_GT(e.stats().kick_events, 1'100'000u);
  EXPECT_LT(e.stats().collisions, 1u << 20);
}

// The progress watchdog: when watch_events events move time by no more than the collapse
// window it throws StuckError (one line) instead of looping; it never changes a result (the
// same run looked at every 16 events and every 2^24 gives the same state bit for bit). The
// kick events of the test above, 2^16 of them in 0.066 < 1.5 time units, stand in for a
// damaged state that loops in place.
TEST(EngineState, WatchdogStopsALoopWithoutProgressAndChangesNothing) {
  EngineParams p;
  const uint32_t n = 200;
  p.box_length = std::cbrt(n * M_PI / 6 / 0.2);
  p.restitution = 1.0;
  p.collapse_window = 1.5;
  p.forcing = WhiteNoiseParams{1e-3, 1e-6, 2, 7};
  p.watch_events = 1u << 16;
  const auto pos = lattice_positions(n, p.box_length);
  const auto vel = maxwellian_velocities(n, 1.0, 2);
  Engine e(p, pos, vel);
  try {
    e.advance_to(1.2);
    ADD_FAILURE() << "no StuckError";
  } catch (const StuckError& err) {
    const std::string what = err.what();
    EXPECT_NE(what.find("no progress"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_LT(e.time(), 0.1);
  }
  // Sound progress (the window below what 2^4 events take) passes, with the same numbers.
  const StateCase c{.n = 60, .kicked = 10};
  EngineParams q = params(c);
  q.collapse_window = 1e-12;
  EngineParams often = q;
  often.watch_events = 16;
  Engine a(q, lattice_positions(c.n, q.box_length), maxwellian_velocities(c.n, 1.0, 3));
  Engine b(often, lattice_positions(c.n, q.box_length), maxwellian_velocities(c.n, 1.0, 3));
  ASSERT_NO_THROW(a.advance_to(3.0));
  ASSERT_NO_THROW(b.advance_to(3.0));
  EXPECT_GT(a.stats().collisions, 200u);
  EXPECT_EQ(a.save_state(), b.save_state());
  EXPECT_THROW(Engine(EngineParams{.box_length = 5, .watch_events = 3}, pos, vel),
               std::invalid_argument);
}

}  // namespace
}  // namespace grangas
