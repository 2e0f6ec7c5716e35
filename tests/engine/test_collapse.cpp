// Collisions near inelastic collapse: round-off contacts, the guard, the TC model and the
// approach-speed histogram of the fast engine (docs/collapse.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/engine.hpp"
#include "engine/initial_state.hpp"
#include "theory/enskog.hpp"
#include "theory/sonine_theory.hpp"

namespace grangas {
namespace {

EngineParams two_body_params() {
  EngineParams p;
  p.box_length = 6;
  p.restitution = 0.1;
  p.guard_speed = 1e-8;
  return p;
}

uint64_t speed_total(const EngineStats& s) {
  uint64_t n = 0;
  for (uint64_t c : s.approach_speed) n += c;
  return n;
}

// A pair left overlapping by round-off (distance 1 - 4e-16) while sliding apart tangentially
// with a normal approach speed of 1e-12: along its path the overlap deepens by
// bb^2 / dv2 ~ 1e-24, far below the 8e-16 it has, so it is a graze and must not collide.
// (It did before: "gap <= 0 and approaching -> now" made it a guarded collision.)
TEST(EngineCollapse, RoundOffGrazeDoesNotCollide) {
  EngineParams p = two_body_params();
  const double d = 1.0 - 4e-16;
  std::vector<Vec3> pos{{2, 3, 3}, {2 + d, 3, 3}}, vel{{1e-12, 0.5, 0}, {0, -0.5, 0}};
  Engine eng(p, pos, vel);
  eng.advance_to(0.5);
  EXPECT_EQ(eng.stats().collisions, 0u);
  EXPECT_GT(eng.min_pair_distance_all_pairs(), 1.0 - 1e-15);  // it separated
}

// The same overlap but approaching head-on at speed 1: a real contact, collided now.
TEST(EngineCollapse, RoundOffHeadOnCollidesNow) {
  EngineParams p = two_body_params();
  const double d = 1.0 - 4e-16;
  std::vector<Vec3> pos{{2, 3, 3}, {2 + d, 3, 3}}, vel{{0.5, 0, 0}, {-0.5, 0, 0}};
  Engine eng(p, pos, vel);
  std::vector<CollisionRecord> log;
  eng.set_collision_log(&log);
  eng.advance_to(0.5);
  ASSERT_EQ(log.size(), 1u);  // once: the pair that just separated never recollides
  EXPECT_EQ(log[0].time, 0.0);
  EXPECT_EQ(eng.stats().guarded_collisions, 0u);
  const Snapshot s = eng.snapshot();
  EXPECT_NEAR(s.vel[0].x - s.vel[1].x, -0.1, 1e-15);           // g' = -e g
  EXPECT_EQ(eng.stats().approach_speed[kSpeedBinOffset], 1u);  // g_n = 1: the decade [1, 10)
}

// e = 0.1 at nu = 21.4 %, heated: collapse chains (one collision per decade of g_n, the
// restitution) are physical down to g_n ~ sqrt(round-off) sqrt(T); below that they are
// round-off contacts. Measured (N = 2000, 20 tau, seed 7): 0.076 % guarded with the graze
// rule, 2.9 % without it. N = 1000 over 10 tau makes ~13,000 collisions and, at 0.08 %,
// ~10 guarded ones: the bound 0.5 % (65) is beyond any Poisson fluctuation of 10 (p < 1e-20)
// and far below the 2.9 % (~380) of the old rule, so the test separates the two rules.
EngineStats heated_dense(double tc_time, uint32_t n, double t_end) {
  const double nu = 0.214, box = std::cbrt(n * M_PI / 6 / nu), a2 = theory::a2_hs(3, 0.1);
  const double tau = theory::mean_collision_time(nu, 1.0, a2);
  EngineParams p;
  p.box_length = box;
  p.restitution = 0.1;
  p.guard_speed = 1e-8;
  p.tc_time = tc_time * tau;
  p.forcing = WhiteNoiseParams{theory::noise_strength(0.1, nu, 1.0, a2), 0.1 * tau, n, 7};
  Engine eng(p, lattice_positions(n, box), maxwellian_velocities(n, 1.0, 7));
  eng.advance_to(5 * tau);
  const EngineStats a = eng.stats();
  eng.advance_to((5 + t_end) * tau);
  EngineStats d = eng.stats();
  d.collisions -= a.collisions;
  d.guarded_collisions -= a.guarded_collisions;
  d.tc_elastic -= a.tc_elastic;
  for (int k = 0; k < kSpeedBins; ++k) d.approach_speed[k] -= a.approach_speed[k];
  return d;
}

TEST(EngineCollapse, FewGuardedCollisionsAtStrongDissipation) {
  const EngineStats d = heated_dense(0, 1000, 10);
  ASSERT_GT(d.collisions, 8000u);
  EXPECT_LT(double(d.guarded_collisions) / d.collisions, 0.005);
  EXPECT_EQ(speed_total(d), d.collisions);  // every collision is in the histogram once
  EXPECT_EQ(d.tc_elastic, 0u);
}

// TC model with t_c = 1e-3 tau: the collapse chains stop after a few decades (a chain's
// collisions come closer than t_c), so no collision is left for the guard, and slower
// collisions than 1e-6 sqrt(T) (six decades of a chain) are rare.
TEST(EngineCollapse, TcModelEndsCollapseChains) {
  const EngineStats d = heated_dense(1e-3, 1000, 10);
  ASSERT_GT(d.collisions, 8000u);
  EXPECT_GT(d.tc_elastic, 0u);
  EXPECT_EQ(d.guarded_collisions, 0u);
  uint64_t slow = 0;
  for (int k = 0; k < kSpeedBinOffset - 6; ++k) slow += d.approach_speed[k];
  EXPECT_LT(double(slow) / d.collisions, 1e-3);
}

}  // namespace
}  // namespace grangas

namespace grangas {
namespace {

// e = 0 on near-pair lists with headroom 1, so that collisions re-make the lists
// mid-interval: the pair whose collision did so is left touching (g_n = 0 after it), and
// the re-prediction of everyone must still skip it, as after any collision. Once it did
// not: that pair collided again at the same instant (4 such repeats for this seed).
TEST(EngineCollapse, PairThatRemadeTheListsDoesNotRecollideAtOnce) {
  const uint32_t n = 300;
  EngineParams p;
  p.box_length = std::cbrt(n * M_PI / 6 / 0.2);
  p.restitution = 0.0;
  p.guard_speed = 1e-9;
  p.forcing = WhiteNoiseParams{0.5, 0.004, n, 5};
  p.list_headroom = 1.0;
  Engine e(p, lattice_positions(n, p.box_length), maxwellian_velocities(n, 1.0, 3));
  std::vector<CollisionRecord> log;
  e.set_collision_log(&log);
  e.advance_to(2.0);
  const EngineStats& s = e.stats();
  ASSERT_GT(s.rebuilds, s.kick_events + 1 + 3) << "the lists were never re-made";
  size_t repeats = 0;
  for (size_t k = 1; k < log.size(); ++k)
    repeats += log[k].time == log[k - 1].time && std::minmax(log[k].id_a, log[k].id_b) ==
                                                     std::minmax(log[k - 1].id_a, log[k - 1].id_b);
  EXPECT_EQ(repeats, 0u);
}

}  // namespace
}  // namespace grangas
