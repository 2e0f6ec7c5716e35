// The fast engine against the naive O(N^2) reference: same collisions, same final state.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/engine.hpp"
#include "engine/initial_state.hpp"
#include "engine/reference_engine.hpp"

namespace grangas {
namespace {

struct Case {
  uint32_t n;
  double nu, e, t_end;
  int kicked;     // 0 = no forcing
  double tc = 0;  // TC model contact time (0 = off)
  double kick_interval = 0.05;
  // Near-pair lists (engine/near_list.hpp): 0 = as the defaults fall; kOnLists = every
  // interval must run on them (no crossings); kRelists = headroom 1, so that collisions
  // that make the fastest particle faster re-make the lists mid-interval (counted).
  int lists = 0;
  // A mixture (species id % K of each sphere), or the monodisperse gas.
  const Mixture* mixture = nullptr;
};
// kMixed: headroom 1 and kicks every 0.06, so that some intervals run on lists, some are
// re-made mid-interval, and some go on cells (with crossings) after that.
constexpr int kOnLists = 1, kRelists = 2, kMixed = 3;

// Round-off (1e-16) grows by chaos at a few e-folds per collision time; over the short runs
// below (about two collisions per particle) it stays far below these bounds.
constexpr double kTimeTol = 1e-8, kStateTol = 1e-7;

// The fast engine's collisions and final state against the reference's.
void compare_logs(const Case& c, double box, const Engine& fast,
                  const std::vector<CollisionRecord>& log, const testing::ReferenceEngine& ref) {
  for (size_t k = 0; k < std::min(log.size(), ref.log().size()); ++k) {
    const auto& a = log[k];
    const auto& b = ref.log()[k];
    ASSERT_NEAR(a.time, b.time, kTimeTol) << "collision " << k;
    if (std::minmax(a.id_a, a.id_b) != std::minmax(b.id_a, b.id_b) && getenv("GRANGAS_DIAG"))
      for (size_t q = k - 3; q < k + 4; ++q)
        fprintf(stderr, "%zu fast %.15f %u %u | ref %.15f %u %u\n", q, log[q].time, log[q].id_a,
                log[q].id_b, ref.log()[q].time, ref.log()[q].id_a, ref.log()[q].id_b);
    ASSERT_EQ(std::minmax(a.id_a, a.id_b), std::minmax(b.id_a, b.id_b)) << "collision " << k;
  }
  ASSERT_EQ(log.size(), ref.log().size());
  const Snapshot s = fast.snapshot();
  for (uint32_t k = 0; k < c.n; ++k) {
    const uint32_t id = s.id[k];
    for (int d = 0; d < 3; ++d) {
      double dx = s.pos[k][d] - ref.positions()[id][d];
      dx -= box * std::round(dx / box);
      EXPECT_NEAR(dx, 0.0, kStateTol);
      EXPECT_NEAR(s.vel[k][d], ref.velocities()[id][d], kStateTol);
    }
  }
}

// Each case runs on 1 and on 2 threads (the boxes have >= 5 cells a side, so 2 threads
// really split the batch re-prediction) and with each pair kernel (vector: AVX2 where the
// CPU has it, the SSE2 baseline; scalar), against one reference run.
void compare(const Case& c, int calls = 4) {
  // nu = sum_s N_s pi sigma_s^3 / (6 L^3); the lattice spaced for the largest sphere.
  std::vector<uint8_t> species;
  std::vector<double> mass(c.n, 1.0);
  double volume = c.n * M_PI / 6;
  if (c.mixture) {
    volume = 0;
    for (uint32_t k = 0; k < c.n; ++k) {
      species.push_back(uint8_t(k % c.mixture->size()));
      const SpeciesParams& sp = c.mixture->species[species.back()];
      mass[k] = sp.mass;
      volume += M_PI / 6 * sp.diameter * sp.diameter * sp.diameter;
    }
  }
  const double box = std::cbrt(volume / c.nu);
  auto pos = lattice_positions(c.n, box, c.mixture ? c.mixture->max_diameter() : 1.0);
  auto vel =
      c.mixture ? maxwellian_velocities(c.n, 1.0, 11, mass) : maxwellian_velocities(c.n, 1.0, 11);
  std::optional<WhiteNoiseParams> forcing;
  if (c.kicked) forcing = WhiteNoiseParams{0.5, c.kick_interval, uint32_t(c.kicked), 5};
  testing::ReferenceEngine ref(box, c.e, 1e-9, pos, vel, forcing, c.tc);
  if (c.mixture) ref.set_species(*c.mixture, species);
  // One call: the reference has no boundaries, so the fast engine's calls must not matter
  // (the TC memory holds absolute times and outlives advance_to()).
  ref.advance_to(c.t_end);
  ASSERT_GT(ref.log().size(), 2u * c.n) << "the run is too short to test anything";
  using Simd = EngineParams::Simd;
  for (unsigned threads : {1u, 2u})
    for (Simd simd : {Simd::Auto, Simd::Baseline, Simd::Scalar}) {
      SCOPED_TRACE(::testing::Message() << threads << " thread(s), kernel " << int(simd));
      EngineParams p;
      p.box_length = box;
      p.restitution = c.e;
      p.guard_speed = 1e-9;
      p.collapse_window = 0;
      p.forcing = forcing;
      p.reorder_every = 3;
      p.threads = threads;
      p.simd = simd;
      p.tc_time = c.tc;
      if (c.lists == kRelists || c.lists == kMixed) p.list_headroom = 1.0;
      if (c.mixture) p.mixture = *c.mixture;
      Engine fast(p, pos, vel, 0, 0, species);
      ASSERT_EQ(fast.threads(), threads);
      std::vector<CollisionRecord> log;
      fast.set_collision_log(&log);
      // Several calls, so the synchronise/reorder/rebuild path is exercised too.
      for (int k = 1; k <= calls; ++k) fast.advance_to(c.t_end * k / calls);
      if (c.tc > 0) {
        EXPECT_GT(fast.stats().tc_elastic, 0u);
      }
      const EngineStats& st = fast.stats();
      if (c.lists == kOnLists) EXPECT_EQ(st.cell_crossings, 0u) << "an interval ran on cells";
      // One batch per kick and per call; more are the re-made lists.
      if (c.lists == kRelists || c.lists == kMixed)
        EXPECT_GT(st.rebuilds, st.kick_events + calls + 3);
      if (c.lists == kRelists) EXPECT_EQ(st.cell_crossings, 0u);
      if (c.lists == kMixed) EXPECT_GT(st.cell_crossings, 0u);
      compare_logs(c, box, fast, log, ref);
    }
}

TEST(ReferenceEngine, ElasticDenseSameEvents) {
  compare({128, 0.214, 1.0, 1.5, 0});
}
TEST(ReferenceEngine, InelasticSameEvents) {
  compare({128, 0.15, 0.5, 2.0, 0});
}
TEST(ReferenceEngine, GlobalKicksSameEvents) {
  compare({128, 0.214, 0.5, 1.5, 128});
}
// 3 and 4 cells a side, odd N: every row of the batch wraps at the box faces, and the
// vector kernels' four-wide loads run past the ends of short ranges (masked).
TEST(ReferenceEngine, GlobalKicksSmallBoxesSameEvents) {
  compare({21, 0.214, 0.5, 3.0, 20});
  compare({63, 0.214, 0.5, 2.0, 62});
}
// Kicks every 0.01 (~0.05 collision times): every interval runs on near-pair lists, with
// positions drifting out of their cells and the box between kicks.
// A heated case on near-pair lists: every particle kicked (all but one if N is odd).
Case listed(uint32_t n, double nu, double e, double t_end, double kick_interval, int lists,
            double tc = 0) {
  return {.n = n,
          .nu = nu,
          .e = e,
          .t_end = t_end,
          .kicked = int(n & ~1u),
          .tc = tc,
          .kick_interval = kick_interval,
          .lists = lists};
}

TEST(ReferenceEngine, NearListsSameEvents) {
  compare(listed(128, 0.214, 0.5, 1.5, 0.01, kOnLists));
  compare(listed(21, 0.214, 0.5, 3.0, 0.01, kOnLists));
  compare(listed(250, 0.3, 0.2, 1.0, 0.005, kOnLists));
}
// e = 0.1 with the TC model (t_c = 0.002) on lists: elastic contacts within t_c and
// near-collapse recollisions ~1e-11 apart must be found on the lists as on cells.
TEST(ReferenceEngine, NearListsTcModelSameEvents) {
  compare(listed(128, 0.214, 0.1, 1.2, 0.01, kOnLists, 0.002));
}
// Headroom 1: the lists hold only up to the fastest speed at the kick, and collisions that
// pass it re-make them at once; with kicks every 0.045 some re-made intervals go on cells.
TEST(ReferenceEngine, NearListsRemadeMidIntervalSameEvents) {
  compare(listed(128, 0.214, 0.9, 1.5, 0.01, kRelists));
  compare(listed(128, 0.214, 0.9, 1.5, 0.045, kMixed));
}
TEST(ReferenceEngine, FewKicksSameEvents) {
  compare({100, 0.1, 0.3, 3.0, 6});
}
TEST(ReferenceEngine, DiluteSameEvents) {
  compare({64, 0.0429, 0.9, 8.0, 0});
}
// e = 0.1 at high density: clusters form in which a few spheres recollide ~1e-11 apart (a
// guarded near-collapse), and there the order of events is set by round-off. Up to the first
// such burst (t ~ 1.35 for this seed) the fast engine must find every collision the reference does.
TEST(ReferenceEngine, VeryInelasticDenseSameEvents) {
  compare({128, 0.214, 0.1, 1.2, 128});
}
// The TC model (t_c = 0.002, ~1 % of a collision time) elastic within t_c of a contact.
TEST(ReferenceEngine, TcModelSameEvents) {
  compare({128, 0.214, 0.1, 1.2, 128, 0.002});
}
// Many advance_to() boundaries (every ~0.1 collision per particle) against one reference call:
// collisions less than t_c apart across a boundary must still be elastic. Before the TC memory
// outlived the calls, this failed at the first contact a boundary cut.
TEST(ReferenceEngine, TcMemoryOutlivesAdvanceToCalls) {
  compare({128, 0.214, 0.1, 1.2, 128, 0.002}, 64);
}

// Mixtures: contact at (sigma_i + sigma_j) / 2, the reduced-mass rule with a pair restitution
// table, kicks of +-xi in momentum, on cells, on near-pair lists and re-made lists, with few
// kicks; every kernel (the vector kernels read each candidate's radius) and thread count.
const Mixture kTwo{{{1.0, 1.0}, {1.7, 4.0}}, {0.9, 0.7, 0.7, 0.5}};
const Mixture kThree{{{0.8, 0.5}, {1.3, 2.0}, {2.0, 10.0}},
                     {0.8, 0.6, 0.9, 0.6, 0.4, 1.0, 0.9, 1.0, 0.7}};
TEST(ReferenceEngine, MixtureOnCellsSameEvents) {
  compare({.n = 128, .nu = 0.2, .e = 0.5, .t_end = 3.5, .kicked = 0, .mixture = &kTwo});
  compare({.n = 150, .nu = 0.15, .e = 0.5, .t_end = 5.0, .kicked = 0, .mixture = &kThree});
}
TEST(ReferenceEngine, MixtureOnNearListsSameEvents) {
  Case c = listed(128, 0.2, 0.5, 3.0, 0.01, kOnLists);
  c.mixture = &kTwo;
  compare(c);
  c = listed(150, 0.15, 0.5, 4.0, 0.01, kOnLists);
  c.mixture = &kThree;
  compare(c);
}
TEST(ReferenceEngine, MixtureListsRemadeAndFewKicksSameEvents) {
  Case c = listed(128, 0.2, 0.9, 4.0, 0.01, kRelists);
  c.mixture = &kTwo;
  compare(c);
  c = listed(128, 0.2, 0.9, 3.0, 0.08, 0);  // some intervals on lists, some on cells
  c.mixture = &kTwo;
  compare(c);
  compare({.n = 100, .nu = 0.15, .e = 0.3, .t_end = 3.5, .kicked = 6, .mixture = &kThree});
  compare({.n = 128, .nu = 0.2, .e = 0.5, .t_end = 2.5, .kicked = 128, .mixture = &kTwo});
}

}  // namespace
}  // namespace grangas
