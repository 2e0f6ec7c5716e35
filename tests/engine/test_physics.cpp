// Exact limits and conservation laws of the fast engine (tolerances derived in comments).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numeric>

#include "core/errors.hpp"
#include "core/random.hpp"
#include "engine/engine.hpp"
#include "engine/initial_state.hpp"

namespace grangas {
namespace {

double mean(const std::vector<double>& x) {
  return std::accumulate(x.begin(), x.end(), 0.0) / x.size();
}
double std_error(const std::vector<double>& x) {
  const double m = mean(x);
  double s = 0;
  for (double v : x) s += (v - m) * (v - m);
  return std::sqrt(s / (x.size() - 1) / x.size());
}

// Carnahan-Starling contact value and Enskog collision frequency (3D, sigma = m = 1).
double chi_cs(double nu) {
  return (1 - nu / 2) / std::pow(1 - nu, 3);
}

// Elastic hard spheres at nu = 21.4 % started far from equilibrium (all speeds equal):
// collision frequency and pressure must agree with Enskog-Carnahan-Starling, the speed
// distribution must relax to the Maxwellian, and energy must be conserved to round-off.
TEST(EnginePhysics, ElasticGasIsEnskogAndMaxwellian) {
  const uint32_t n = 2048;
  const double nu = 0.214, box = std::cbrt(n * M_PI / 6 / nu), dens = n / std::pow(box, 3);
  std::vector<Vec3> vel(n);
  for (uint32_t i = 0; i < n; ++i) {  // random directions, |v| = sqrt(3): a2 = -0.4 initially
    RandomStream rng(3, Stream::Test, 0, i);
    Vec3 u{rng.normal(), rng.normal(), rng.normal()};
    vel[i] = (std::sqrt(3.0) / norm(u)) * u;
  }
  Vec3 p0{0, 0, 0};
  for (auto& v : vel) p0 += v;
  for (auto& v : vel) v -= (1.0 / n) * p0;
  EngineParams p;
  p.box_length = box;
  p.restitution = 1.0;
  Engine eng(p, lattice_positions(n, box), vel);
  const double k0 = eng.kinetic_energy();
  eng.advance_to(20.0);  // ~100 collisions per particle
  std::vector<double> freq, z, a2;
  const double block = 5.0;
  for (int b = 0; b < 12; ++b) {
    const EngineStats s0 = eng.stats();
    eng.advance_to(eng.time() + block);
    const EngineStats& s = eng.stats();
    freq.push_back(2.0 * (s.collisions - s0.collisions) / (n * block));
    z.push_back(1 + (s.virial - s0.virial) / (2 * (s.ke_integral - s0.ke_integral)));
    const double temp = 2 * eng.kinetic_energy() / (3 * n);
    const Snapshot snap = eng.snapshot();
    double c4 = 0;
    for (const Vec3& v : snap.vel) c4 += std::pow(norm2(v) / (2 * temp), 2);
    a2.push_back(4.0 / 15.0 * c4 / n - 1.0);  // <c^4> = 15/4 (1 + a2)
  }
  const double temp = 2 * eng.kinetic_energy() / (3 * n);
  EXPECT_NEAR(eng.kinetic_energy(), k0, 1e-10 * k0) << "elastic collisions conserve energy";
  const double chi = chi_cs(nu);
  const double w_e = 4 * dens * chi * std::sqrt(M_PI * temp), z_e = 1 + 4 * nu * chi;
  // Both are exact given the true contact value; Carnahan-Starling's g(sigma) is within 0.5 %
  // of simulations at this density. Blocks of ~27 collision times are uncorrelated.
  EXPECT_NEAR(mean(freq), w_e, 4 * std_error(freq) + 0.005 * w_e);
  EXPECT_NEAR(mean(z), z_e, 4 * std_error(z) + 0.005 * z_e);
  // Maxwellian: a2 = 0. Per snapshot SE = (4/15) sqrt(Var c^4 = 45) / sqrt(N) = 0.040;
  // 12 snapshots pooled: 0.0115. 4 SE.
  EXPECT_NEAR(mean(a2), 0.0, 4 * 0.040 / std::sqrt(12.0));
  EXPECT_LT(std::abs(mean(a2)), 0.1) << "the initial a2 = -0.4 must have relaxed";
}

struct Heated {
  uint32_t n = 1000;
  double nu = 0.214, e = 0.5;
  uint32_t kicked = 1000;
};

Engine make_heated(const Heated& h, double& strength, double& interval) {
  const double box = std::cbrt(h.n * M_PI / 6 / h.nu), dens = h.n / std::pow(box, 3);
  const double w_e = 4 * dens * chi_cs(h.nu) * std::sqrt(M_PI);
  strength = (1 - h.e * h.e) * w_e / 6;  // Enskog balance 2F = zeta T at T = 1
  const double dtbar = 0.1 / w_e;
  interval = dtbar * h.kicked / h.n;
  EngineParams p;
  p.box_length = box;
  p.restitution = h.e;
  p.guard_speed = 1e-8;
  p.collapse_window = 1e-9;
  p.forcing = WhiteNoiseParams{strength, interval, h.kicked, 21};
  return Engine(p, lattice_positions(h.n, box), maxwellian_velocities(h.n, 1.0, 4));
}

// Heated inelastic gas: momentum stays zero, spheres never overlap, the energy books
// balance exactly, and the injected power is 3 N F within its sampling error.
void check_heated(const Heated& h) {
  double f, dt;
  Engine eng = make_heated(h, f, dt);
  eng.advance_to(5.0);
  const EngineStats s0 = eng.stats();
  const double k0 = eng.kinetic_energy(), t0 = eng.time();
  for (int b = 0; b < 8; ++b) {
    eng.advance_to(eng.time() + 2.0);
    const Vec3 mom = eng.momentum();
    // Each velocity update rounds at ~2e-16 |v|; the errors of the total random-walk.
    const double updates = double(eng.stats().collisions + eng.stats().kicks);
    EXPECT_LT(norm(mom), 1e-14 * std::sqrt(updates) + 1e-13);
    EXPECT_GE(eng.min_pair_distance_all_pairs(), 1.0 - 1e-9);
  }
  const EngineStats& s = eng.stats();
  const double inj = s.injected_energy - s0.injected_energy;
  const double dis = s.dissipated_energy - s0.dissipated_energy;
  const double k1 = eng.kinetic_energy(), w = eng.time() - t0;
  EXPECT_NEAR(k1 - k0, inj - dis, 1e-9 * inj) << "energy books: dK = injected - dissipated";
  // Steady state: |dK| = |inj - dis| within 4 std of K (Var K = 3 N T^2 / 2 for near-MB).
  const double temp = 2 * (s.ke_integral - s0.ke_integral) / (3 * h.n * w);
  EXPECT_LT(std::abs(inj - dis), 4 * std::sqrt(1.5 * h.n) * temp * 1.5);
  // Injected energy: mean 3 N F w. Per kicked particle, gain = xi.v + xi^2/2 summed over a
  // pair gives xi.(va - vb) + |xi|^2 with Var = s2 6T + 6 s2^2, s2 = 2 F dtbar.
  const double dtbar = dt * h.n / h.kicked, s2 = 2 * f * dtbar;
  const double pairs = double(s.kicks - s0.kicks) / 2;
  const double se = std::sqrt(pairs * (6 * s2 * temp + 6 * s2 * s2));
  EXPECT_NEAR(inj, 3 * h.n * f * w, 4 * se + 3 * f * dtbar * h.n);  // + one event of edge effect
  EXPECT_GT(s.collisions - s0.collisions, 10u * h.n);
}

TEST(EnginePhysics, HeatedGlobalKicks) {
  check_heated({});
}
TEST(EnginePhysics, HeatedFewKicks) {
  check_heated({500, 0.1, 0.7, 20});
}

// Same parameters, same numbers; another seed, other numbers.
TEST(EnginePhysics, Reproducible) {
  auto run = [](uint64_t seed) {
    const uint32_t n = 500;
    const double box = std::cbrt(n * M_PI / 6 / 0.2);
    EngineParams p;
    p.box_length = box;
    p.restitution = 0.4;
    p.guard_speed = 1e-8;
    p.forcing = WhiteNoiseParams{0.8, 0.01, n, seed};
    Engine eng(p, lattice_positions(n, box), maxwellian_velocities(n, 1.0, seed));
    eng.advance_to(3.0);
    return eng.snapshot();
  };
  const Snapshot a = run(1), b = run(1), c = run(2);
  EXPECT_EQ(0, std::memcmp(a.vel.data(), b.vel.data(), a.vel.size() * sizeof(Vec3)));
  EXPECT_EQ(0, std::memcmp(a.pos.data(), b.pos.data(), a.pos.size() * sizeof(Vec3)));
  EXPECT_NE(0, std::memcmp(a.vel.data(), c.vel.data(), a.vel.size() * sizeof(Vec3)));
}

// Three spheres in a row with e = 0.05: the middle one rattles between the others with
// geometrically shrinking speeds (inelastic collapse). The guard ends the sequence.
TEST(EnginePhysics, CollapseGuardEndsACollapse) {
  std::vector<Vec3> pos = {{2, 5, 5}, {3.2, 5, 5}, {4.4, 5, 5}};
  std::vector<Vec3> vel = {{1, 0, 0}, {0, 0, 0}, {-1, 0, 0}};
  EngineParams p;
  p.box_length = 10;
  p.restitution = 0.05;
  p.guard_speed = 1e-6;
  p.collapse_window = 1e-12;
  Engine eng(p, pos, vel);
  eng.advance_to(5.0);
  EXPECT_GT(eng.stats().guarded_collisions, 0u);
  EXPECT_GE(eng.min_pair_distance_all_pairs(), 1.0 - 1e-9);
  EXPECT_NEAR(norm(eng.momentum()), 0.0, 1e-14);
}

// The collapse detector stops a run whose events stop advancing time.
TEST(EnginePhysics, CollapseDetectorThrows) {
  EngineParams p;
  const uint32_t n = 200;
  p.box_length = std::cbrt(n * M_PI / 6 / 0.3);
  p.restitution = 1.0;
  p.collapse_window = 1e9;  // no run can advance that far in 2^20 events
  Engine eng(p, lattice_positions(n, p.box_length), maxwellian_velocities(n, 1.0, 1));
  EXPECT_THROW(eng.advance_to(1e6), CollapseError);
}

// The same with segments of N collisions (the unforced runs' re-sort schedule): the window
// spans the segments, so 2^20 collisions are reached although every segment holds only 200.
TEST(EnginePhysics, CollapseDetectorSpansCollisionCountedSegments) {
  EngineParams p;
  const uint32_t n = 200;
  p.box_length = std::cbrt(n * M_PI / 6 / 0.3);
  p.restitution = 1.0;
  p.collapse_window = 1e9;
  p.reorder_collisions = n;
  Engine eng(p, lattice_positions(n, p.box_length), maxwellian_velocities(n, 1.0, 1));
  EXPECT_THROW(eng.advance_to(1e6), CollapseError);
  EXPECT_GT(eng.stats().rebuilds, 1000u);  // many segments ended on their count
}

}  // namespace
}  // namespace grangas

namespace grangas {
namespace {

// A fresh engine built from a synchronised snapshot (as a checkpoint stores it) continues
// exactly as the original: same positions, velocities and counters, bit for bit.
void check_resume(uint32_t kicked) {
  double f, dt;
  Heated h;
  h.n = 600;
  h.kicked = kicked;
  Engine a = make_heated(h, f, dt);
  a.advance_to(2.0);
  const Snapshot s = a.snapshot();
  const EngineStats stats = a.stats();
  const uint64_t step = a.kick_step();
  a.advance_to(3.0);
  a.advance_to(4.0);
  std::vector<Vec3> pos(h.n), vel(h.n);
  for (uint32_t k = 0; k < h.n; ++k) pos[s.id[k]] = s.pos[k], vel[s.id[k]] = s.vel[k];
  const double box = s.box_length;
  EngineParams p;
  p.box_length = box;
  p.restitution = h.e;
  p.guard_speed = 1e-8;
  p.collapse_window = 1e-9;
  p.forcing = WhiteNoiseParams{f, dt, h.kicked, 21};
  Engine b(p, pos, vel, s.time, step);
  b.restore_stats(stats);
  b.advance_to(3.0);
  b.advance_to(4.0);
  const Snapshot sa = a.snapshot(), sb = b.snapshot();
  ASSERT_EQ(sa.id, sb.id);
  EXPECT_EQ(0, std::memcmp(sa.pos.data(), sb.pos.data(), sa.pos.size() * sizeof(Vec3)));
  EXPECT_EQ(0, std::memcmp(sa.vel.data(), sb.vel.data(), sa.vel.size() * sizeof(Vec3)));
  EXPECT_EQ(a.stats().collisions, b.stats().collisions);
  EXPECT_EQ(a.stats().ke_integral, b.stats().ke_integral);
  EXPECT_EQ(a.stats().virial, b.stats().virial);
  EXPECT_GT(a.stats().collisions, stats.collisions + 1000);
}

TEST(EngineResume, GlobalKicksBitForBit) {
  check_resume(600);
}
TEST(EngineResume, FewKicksBitForBit) {
  check_resume(10);
}

}  // namespace
}  // namespace grangas
